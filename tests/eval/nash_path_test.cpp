#include "common/eval/nash_path.hpp"

#include <gtest/gtest.h>

#include "common/eval/evaluation.hpp"
#include "common/games/grid_games.hpp"
#include "common/games/matrix_games.hpp"
#include "tests/eval/grid_policies.hpp"
#include "tests/eval/scripted_game.hpp"

namespace lamas {
namespace {

using namespace lamas::testing;  // NOLINT: test vocabulary (Move shorthands, tables)

TEST(FollowsNashPath, GG1NonInterferingShortestPathsAreANashPath) {
  const GamePtr gg1 = MakeGG1();
  EXPECT_TRUE(FollowsNashPath(*gg1, CellPolicy(gg1, {kGG1Agent1, kGG1Agent2})));
}

TEST(FollowsNashPath, GG1AgentsHeadingForTheSameCellAreNotANashPath) {
  // Agent 1 Right and agent 2 Left from (0 2): both aim at cell 1 and bounce forever.
  const GamePtr gg1 = MakeGG1();
  CellMoves agent1 = kGG1Agent1;
  CellMoves agent2 = kGG1Agent2;
  agent1[0] = R;
  agent2[2] = L;
  EXPECT_FALSE(FollowsNashPath(*gg1, CellPolicy(gg1, {agent1, agent2})));
}

TEST(FollowsNashPath, GG1ACollisionOnTheWayIsNotANashPath) {
  // H&W's agent 1 path against its mirror image: both step into cell 4 at step 2.
  const GamePtr gg1 = MakeGG1();
  const CellMoves mirror = {U, L, U, U, L, L, R, L, L};  // 2 -> 5 -> 4 -> 3 -> 6
  EXPECT_FALSE(FollowsNashPath(*gg1, CellPolicy(gg1, {kGG1Agent1, mirror})));
}

TEST(FollowsNashPath, GG1ADetourIsNotANashPath) {
  // Agent 2 turns Down at 7 (2 -> 5 -> 8 -> 7 -> 4 ...): agent 1 ends the game at
  // step 4 while agent 2 is still on its way.
  const GamePtr gg1 = MakeGG1();
  CellMoves agent2 = kGG1Agent2;
  agent2[7] = D;
  EXPECT_FALSE(FollowsNashPath(*gg1, CellPolicy(gg1, {kGG1Agent1, agent2})));
}

TEST(FollowsNashPath, GG2CentrePlusBarrierIsANashPathForEitherAssignment) {
  for (bool two_way : {false, true}) {
    const GamePtr gg2 = MakeGG2(two_way);
    EXPECT_TRUE(FollowsNashPath(*gg2, CellPolicy(gg2, {kGG2Centre, kGG2Barrier}))) << two_way;
    EXPECT_TRUE(FollowsNashPath(*gg2, CellPolicy(gg2, {kGG2Barrier, kGG2Centre}))) << two_way;
  }
}

TEST(FollowsNashPath, GG2BothAgentsThroughTheCentreIsNotANashPath) {
  const GamePtr gg2 = MakeGG2();
  EXPECT_FALSE(FollowsNashPath(*gg2, CellPolicy(gg2, {kGG2Centre, kGG2Centre})));
}

TEST(FollowsNashPath, GG2BothAgentsThroughTheBarriersIsNotANashPath) {
  // In the branch where both barriers let them through they arrive together in
  // three steps, but either agent would rather take the centre.
  const GamePtr gg2 = MakeGG2();
  const JointPolicy both = CellPolicy(gg2, {kGG2Barrier, kGG2Barrier});
  EXPECT_FALSE(FollowsNashPath(*gg2, both));
  EXPECT_GT(JudgePolicy(*gg2, both, gg2->start_state()).nash_conv, 1.0);
}

// The repeated prisoner's dilemma as a one-state game (C = 0, D = 1).
ScriptedGame PrisonersDilemma() {
  ScriptedGame game(2, 1);
  game.set_actions(0, {2, 2});
  game.set_outcomes(0, {0, 0}, {Step(0, {3.0, 3.0})});
  game.set_outcomes(0, {0, 1}, {Step(0, {0.0, 5.0})});
  game.set_outcomes(0, {1, 0}, {Step(0, {5.0, 0.0})});
  game.set_outcomes(0, {1, 1}, {Step(0, {1.0, 1.0})});
  return game;
}

JointPolicy Pure(int row, int column) {
  JointPolicy policy(1, 2);
  policy.set_action(0, 0, row);
  policy.set_action(0, 1, column);
  return policy;
}

TEST(FollowsNashPath, NonGridGamesUseNashConvOfThePurePolicy) {
  const ScriptedGame pd = PrisonersDilemma();
  EXPECT_TRUE(FollowsNashPath(pd, Pure(1, 1)));
  EXPECT_FALSE(FollowsNashPath(pd, Pure(0, 0)));
  EXPECT_FALSE(FollowsNashPath(pd, Pure(0, 1)));  // agent 1 would rather defect too
}

TEST(FollowsNashPath, CountsThePureEquilibriaOfTheBuiltInMatrixGames) {
  // PD: (D,D); coordination: (A,A), (B,B); climbing: (a,a) = 11, (b,b) = 7;
  // matching pennies: none.
  const std::vector<std::pair<std::string, int>> expected = {
      {"pd", 1}, {"coordination", 2}, {"climbing", 2}, {"pennies", 0}};
  for (const auto& [name, equilibria] : expected) {
    const GamePtr game = MakeMatrixGame(MatrixGameSpecByName(name));
    const StateId s = game->start_state();
    int found = 0;
    for (int row = 0; row < game->num_actions(s, 0); ++row) {
      for (int column = 0; column < game->num_actions(s, 1); ++column) {
        JointPolicy policy(game->num_states(), 2);
        policy.set_action(s, 0, row);
        policy.set_action(s, 1, column);
        found += FollowsNashPath(*game, policy);
      }
    }
    EXPECT_EQ(found, equilibria) << name;
  }
}

TEST(PolicyPaths, GG1ListsEveryVisitedCellFromTheStart) {
  const GamePtr gg1 = MakeGG1();
  const auto paths = PolicyPaths(*gg1, CellPolicy(gg1, {kGG1Agent1, kGG1Agent2}));
  EXPECT_EQ(paths, (std::vector<std::vector<int>>{{0, 3, 4, 5, 8}, {2, 5, 8, 7, 6}}));
}

TEST(PolicyPaths, GG2FollowsTheBranchWhereTheBarrierLetsTheAgentThrough) {
  const GamePtr gg2 = MakeGG2();
  const auto paths = PolicyPaths(*gg2, CellPolicy(gg2, {kGG2Barrier, kGG2Centre}));
  EXPECT_EQ(paths, (std::vector<std::vector<int>>{{0, 3, 6, 7}, {2, 1, 4, 7}}));
}

TEST(PolicyPaths, StopsAtMaxStepsWhenThePolicyLoops) {
  const GamePtr gg1 = MakeGG1();
  const auto paths = PolicyPaths(*gg1, CellPolicy(gg1, {kGG2Centre, kGG2Centre}), 3);
  EXPECT_EQ(paths, (std::vector<std::vector<int>>{{0, 0, 0, 0}, {2, 2, 2, 2}}));
}

TEST(RenderPolicy, GG1DrawsBothPathsInStepOrderWithTheGoals) {
  const GamePtr gg1 = MakeGG1();
  // Cell 8: agent 2 passes at step 2, agent 1 arrives at step 4, and it is goal a.
  EXPECT_EQ(RenderPolicy(*gg1, CellPolicy(gg1, {kGG1Agent1, kGG1Agent2})),
            "2b  2   21a\n"
            "1   1   21\n"
            "1   .   2\n"
            "agent 1: Up Right Right Up\n"
            "agent 2: Up Up Left Left\n");
}

TEST(RenderPolicy, GG2MarksTheBarrierCells) {
  const GamePtr gg2 = MakeGG2();
  EXPECT_EQ(RenderPolicy(*gg2, CellPolicy(gg2, {kGG2Centre, kGG2Barrier})),
            ".    12ab 2\n"
            ".    1    2\n"
            "1^   1    2^\n"
            "agent 1: Right Up Up\n"
            "agent 2: Up Up Left\n");
}

TEST(RenderPolicy, NonGridGamesListTheActionsOfEveryReachableState) {
  // s0 -> s1 (s2 is never reached), s1 loops.
  ScriptedGame game(2, 3);
  game.set_actions(0, {2, 1});
  game.set_actions(1, {1, 3});
  game.set_actions(2, {1, 1});
  game.set_outcomes(0, {1, 0}, {Step(1, {0.0, 0.0})});
  game.set_outcomes(1, {0, 2}, {Step(1, {0.0, 0.0})});
  JointPolicy policy(3, 2);
  policy.set_action(0, 0, 1);
  policy.set_action(0, 1, 0);
  policy.set_action(1, 0, 0);
  policy.set_action(1, 1, 2);
  EXPECT_EQ(RenderPolicy(game, policy), "s0: a1 a0\ns1: a0 a2\n");
}

TEST(NashPathJudge, VerdictsEqualFollowsNashPathAndOnlyChangedPoliciesAreJudged) {
  const GamePtr gg1 = MakeGG1();
  const JointPolicy nash = CellPolicy(gg1, {kGG1Agent1, kGG1Agent2});
  JointPolicy idle(gg1->num_states(), gg1->num_agents());  // the first action everywhere
  for (StateId s = 0; s < gg1->num_states(); ++s) {
    for (int i = 0; i < gg1->num_agents() && !gg1->is_terminal(s); ++i) idle.set_action(s, i, 0);
  }
  JointPolicy other = nash;
  const StateId start = gg1->start_state();
  other.set_action(start, 0, (nash.action(start, 0) + 1) % gg1->num_actions(start, 0));
  NashPathJudge judge(*gg1);
  const JointPolicy sequence[] = {nash, nash, other, other, nash, idle, idle, nash};
  for (const JointPolicy& policy : sequence) {
    EXPECT_EQ(judge.follows(policy), FollowsNashPath(*gg1, policy));
  }
  EXPECT_EQ(judge.judged(), 5);  // nash, other, nash, idle, nash
}

// A state no agent pair of the policy's roll-out stands on together.
StateId AStateOffThePath(const GridGame& game, const JointPolicy& policy) {
  const std::vector<std::vector<int>> cells = PolicyPaths(game, policy);
  for (StateId s = 0; s < game.num_states(); ++s) {
    if (game.is_terminal(s)) continue;
    const std::vector<int> at = game.positions(s);
    bool on_path = false;
    for (std::size_t t = 0; t < cells[0].size(); ++t)
      on_path = on_path || (at[0] == cells[0][t] && at[1] == cells[1][t]);
    if (!on_path) return s;
  }
  return kNoState;
}

JointPolicy WithAnotherAction(const MarkovGame& game, JointPolicy policy, StateId s, int agent) {
  policy.set_action(s, agent, (policy.action(s, agent) + 1) % game.num_actions(s, agent));
  return policy;
}

// A roll-out reads the policy only where it goes, so a change elsewhere
// cannot change the verdict and is not judged; a change on the way is.
TEST(NashPathJudge, APolicyChangedOnlyOffItsRollOutKeepsItsVerdictWithoutAJudgment) {
  const GamePtr gg1 = MakeGG1();
  const auto& grid = dynamic_cast<const GridGame&>(*gg1);
  const JointPolicy nash = CellPolicy(gg1, {kGG1Agent1, kGG1Agent2});
  const StateId off = AStateOffThePath(grid, nash);
  ASSERT_NE(off, kNoState);
  NashPathJudge judge(*gg1);
  EXPECT_TRUE(judge.follows(nash));
  const JointPolicy changed_off =
      WithAnotherAction(*gg1, WithAnotherAction(*gg1, nash, off, 0), off, 1);
  EXPECT_EQ(judge.follows(changed_off), FollowsNashPath(*gg1, changed_off));
  EXPECT_EQ(judge.judged(), 1);
  const JointPolicy changed_on = WithAnotherAction(*gg1, changed_off, gg1->start_state(), 1);
  EXPECT_EQ(judge.follows(changed_on), FollowsNashPath(*gg1, changed_on));
  EXPECT_EQ(judge.judged(), 2);
}

// What a learner gives the judge: its greedy actions one by one, and its
// whole greedy policy, built (counted here) only for a judgment.
struct CountingSource {
  JointPolicy current;
  mutable int built = 0;
  int greedy_action(StateId s, int agent) const { return current.action(s, agent); }
  JointPolicy greedy_policy() const {
    ++built;
    return current;
  }
};

TEST(NashPathJudge, TheGreedyFormBuildsThePolicyOnlyForAJudgmentAndGivesFollowsNashPathsVerdicts) {
  const GamePtr gg1 = MakeGG1();
  const JointPolicy nash = CellPolicy(gg1, {kGG1Agent1, kGG1Agent2});
  const StateId off = AStateOffThePath(dynamic_cast<const GridGame&>(*gg1), nash);
  const JointPolicy changed_off = WithAnotherAction(*gg1, nash, off, 0);
  const JointPolicy changed_on = WithAnotherAction(*gg1, nash, gg1->start_state(), 0);
  NashPathJudge judge(*gg1);
  CountingSource source;
  for (const JointPolicy& policy : {nash, changed_off, nash, changed_on, changed_on, nash}) {
    source.current = policy;
    EXPECT_EQ(judge.follows_greedy(source), FollowsNashPath(*gg1, policy));
  }
  EXPECT_EQ(judge.judged(), 3);  // nash, changed_on, nash
  EXPECT_EQ(source.built, 3);

  // Any other game's verdict may read every state: the policy is built each
  // time, and judged when it changed.
  const ScriptedGame pd = PrisonersDilemma();
  NashPathJudge pd_judge(pd);
  CountingSource pd_source;
  for (const JointPolicy& policy : {Pure(1, 1), Pure(1, 1), Pure(0, 1)}) {
    pd_source.current = policy;
    EXPECT_EQ(pd_judge.follows_greedy(pd_source), FollowsNashPath(pd, policy));
  }
  EXPECT_EQ(pd_judge.judged(), 2);
  EXPECT_EQ(pd_source.built, 3);
}

}  // namespace
}  // namespace lamas
