// Nash-Q on Hu & Wellman's grid games with their offline protocol (JMLR 2003,
// section 5.3): random distinct non-goal starts, uniform random actions,
// gamma 0.99, 5000 episodes.
#include <gtest/gtest.h>

#include "common/baselines/nash_q_learner.hpp"
#include "common/eval/nash_path.hpp"
#include "common/games/grid_game.hpp"
#include "common/games/grid_games.hpp"

namespace lamas {
namespace {

RunConfig OfflineConfig(double alpha) {
  RunConfig config;
  config.alpha = alpha;
  config.gamma = 0.99;
  config.explore_uniform = true;
  config.start = StartMode::kRandom;
  config.nash_selection = "first";
  return config;
}

std::unique_ptr<Learner> Train(const GamePtr& game, const RunConfig& config, int seed,
                               int episodes) {
  auto learner = MakeNashQLearner(game, config, seed, 0);
  for (int e = 0; e < episodes; ++e) learner->run_episode(e);
  return learner;
}

const NashQAgent& Agent(const Learner& learner, int i) {
  return dynamic_cast<const NashQAgent&>(dynamic_cast<const PerAgentLearner&>(learner).agent(i));
}

// Table 4 of Hu & Wellman: at (0 2), Q1 = Q2 = 97.0 for (Right, Up), (Up, Left),
// (Up, Up) (= 0.99^3 100) and 95.1 for (Right, Left) (= -1 + 0.99 * 97.0). The
// fixed point is reached with a constant rate: alpha 0.1 over 20000 episodes
// measured the values to 1e-3 (tolerance 0.01). With the paper's alpha = 1/n and
// 5000 episodes (about 95 visits per tuple) the values at (0 2) measured up to 35
// below the fixed point (seeds 1..3: 0.0 to 1.5, 6 to 17, 7 to 35 below): the 1/n average keeps
// every early, under-valued bootstrapped target (Q-learning with 1/n rates converges at about n^-(1
// - gamma) for gamma = 0.99), so the paper's table is the analytic fixed point, and the 1/n
// protocol is judged by its policy below.
TEST(NashQGrid, ConstantRateConvergesToTheNashQValuesOfTable4) {
  const GamePtr game = MakeGG1();
  const auto learner = Train(game, OfflineConfig(0.1), 1, 20000);
  const double v97 = 0.99 * 0.99 * 0.99 * 100.0;
  const double v95 = -1.0 + 0.99 * v97;
  const auto& grid = dynamic_cast<const GridGame&>(*game);
  const int start_cells[] = {0, 2};
  const StateId s = grid.state_of(start_cells);
  ASSERT_EQ(s, game->start_state());
  // Local actions: agent 1 at cell 0 (Right, Up), agent 2 at cell 2 (Left, Up).
  for (int i = 0; i < 2; ++i) {
    for (int layer = 0; layer < 2; ++layer) {
      const NashQAgent& agent = Agent(*learner, i);
      EXPECT_NEAR(agent.q(layer, s, 0, 0), v95, 0.01) << "agent " << i << " layer " << layer;
      EXPECT_NEAR(agent.q(layer, s, 0, 1), v97, 0.01);
      EXPECT_NEAR(agent.q(layer, s, 1, 0), v97, 0.01);
      EXPECT_NEAR(agent.q(layer, s, 1, 1), v97, 0.01);
    }
  }
  EXPECT_TRUE(FollowsNashPath(*game, learner->greedy_policy()));
}

// Fixed seeds 1..5; with first-Nash on both sides all of seeds 1..50 measured a
// Nash path (H&W Table 11: 100%).
TEST(NashQGrid, OfflineFirstNashLearnersFollowANashPathInGridGameOne) {
  const GamePtr game = MakeGG1();
  for (int seed = 1; seed <= 5; ++seed) {
    const auto learner = Train(game, OfflineConfig(0.0), seed, 5000);
    EXPECT_TRUE(FollowsNashPath(*game, learner->greedy_policy())) << "seed " << seed;
  }
}

// Statistical, fixed seeds: first-Nash learners on GG2 measured a Nash path in 47
// of seeds 1..50 (H&W Table 12 report 68%); at least 8 of seeds 1..10 must.
TEST(NashQGrid, OfflineFirstNashLearnersMostlyFollowANashPathInGridGameTwo) {
  const GamePtr game = MakeGG2();
  int nash = 0;
  for (int seed = 1; seed <= 10; ++seed) {
    nash += FollowsNashPath(*game, Train(game, OfflineConfig(0.0), seed, 5000)->greedy_policy());
  }
  EXPECT_GE(nash, 8);
}

}  // namespace
}  // namespace lamas
