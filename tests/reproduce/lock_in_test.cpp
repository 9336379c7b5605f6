#include "common/experiments/reproduce/lock_in.hpp"

#include <gtest/gtest.h>

#include "common/games/grid_games.hpp"
#include "tests/eval/grid_policies.hpp"

namespace lamas {
namespace {

using testing::CellMoves;
using testing::CellPolicy;

// From (0 2) agent 1 goes Right and agent 2 Left: both aim at cell 1, collide,
// bounce back to (0 2), and do it again:
//   b . a
//   . . .
//   1>x<2
JointPolicy CollidingPolicy(const GamePtr& game) {
  CellMoves agent1 = testing::kGG1Agent1;
  CellMoves agent2 = testing::kGG1Agent2;
  agent1[0] = testing::R;
  agent2[2] = testing::L;
  return CellPolicy(game, {agent1, agent2});
}

// Every automaton plays its policy action with probability `p`.
ProbabilityTable TableFollowing(const MarkovGame& game, const JointPolicy& policy, double p) {
  ProbabilityTable table(game);
  for (StateId s : NonTerminalStates(game)) {
    for (int i = 0; i < game.num_agents(); ++i) {
      const AutomatonId id = table.automaton(s, i);
      const int r = table.num_actions(id);
      std::vector<double> values(r, (1.0 - p) / (r - 1));
      values[policy.action(s, i)] = p;
      table.assign(id, values);
    }
  }
  return table;
}

TEST(LockIn, ACollisionLoopWithCertainAutomataIsLocked) {
  const GamePtr gg1 = MakeGG1();
  const JointPolicy policy = CollidingPolicy(gg1);
  const ProbabilityTable table = TableFollowing(*gg1, policy, 0.995);
  const LockIn lock = DetectLockIn(*gg1, policy, &table);
  EXPECT_TRUE(lock.cycles);
  EXPECT_TRUE(lock.locked);
  ASSERT_EQ(lock.cycle.size(), 1u);
  EXPECT_EQ(gg1->state_name(lock.cycle[0]), "(0 2)");
}

TEST(LockIn, TheSameLoopWithUncertainAutomataOnlyCycles) {
  const GamePtr gg1 = MakeGG1();
  const JointPolicy policy = CollidingPolicy(gg1);
  const ProbabilityTable table = TableFollowing(*gg1, policy, 0.9);
  const LockIn lock = DetectLockIn(*gg1, policy, &table);
  EXPECT_TRUE(lock.cycles);
  EXPECT_FALSE(lock.locked);
  EXPECT_FALSE(DetectLockIn(*gg1, policy, nullptr).locked);
}

TEST(LockIn, ANashPathNeverCycles) {
  const GamePtr gg1 = MakeGG1();
  const JointPolicy policy = CellPolicy(gg1, {testing::kGG1Agent1, testing::kGG1Agent2});
  const ProbabilityTable table = TableFollowing(*gg1, policy, 0.999);
  const LockIn lock = DetectLockIn(*gg1, policy, &table);
  EXPECT_FALSE(lock.cycles);
  EXPECT_FALSE(lock.locked);
}

TEST(LockIn, TheGG2BarrierIsNotMistakenForALoop) {
  // A barrier move that fails keeps the agent in place; the rollout takes the
  // branch where it succeeds, so a Nash path with a barrier crossing is no loop.
  const GamePtr gg2 = MakeGG2();
  const JointPolicy policy = CellPolicy(gg2, {testing::kGG2Barrier, testing::kGG2Centre});
  EXPECT_FALSE(DetectLockIn(*gg2, policy, nullptr).cycles);
}

}  // namespace
}  // namespace lamas
