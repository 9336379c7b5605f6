#include <gtest/gtest.h>

#include "common/baselines/abtahi_learner.hpp"
#include "common/core/error.hpp"
#include "common/eval/nash_path.hpp"
#include "common/games/grid_games.hpp"
#include "tests/baselines/toy_chain_game.hpp"

namespace lamas {
namespace {

using testing::ToyChainGame;

// Hand computation with a = 0.5, b = 0.25 on two-action automata (Eqs. 5, 6):
// penalty on action i: p_i <- 0.75 p_i, p_j <- 0.25 + 0.75 p_j;
// reward on action i:  p_i <- p_i + 0.5 (1 - p_i), p_j <- 0.5 p_j.
TEST(Abtahi, PathIsRewardedOnlyWhenItsCostBeatsTheRunningMean) {
  const ToyChainGame game;
  ProbabilityTable table(game);
  const LinearScheme scheme{0.5, 0.25};
  const AutomatonId s0 = table.automaton(0, 0);
  const AutomatonId s1 = table.automaton(1, 0);
  PathCost cost;

  // First goal: CP = 4 / 100 is not below T = 0, so every visit is penalised;
  // s1 was visited twice with action 1 and is penalised twice.
  EXPECT_FALSE(ReinforcePath(table, {{s0, 0}, {s1, 1}, {s1, 1}}, true, 4, 100.0, cost, scheme));
  EXPECT_DOUBLE_EQ(table.probabilities(s0)[0], 0.375);
  EXPECT_DOUBLE_EQ(table.probabilities(s1)[1], 0.75 * 0.375);
  EXPECT_DOUBLE_EQ(table.probabilities(s1)[0], 0.25 + 0.75 * 0.625);
  EXPECT_DOUBLE_EQ(cost.average, 0.04);

  // Second goal: CP = 0.02 < 0.04, rewarded; T becomes the mean 0.03.
  EXPECT_TRUE(ReinforcePath(table, {{s0, 0}}, true, 2, 100.0, cost, scheme));
  EXPECT_DOUBLE_EQ(table.probabilities(s0)[0], 0.375 + 0.5 * 0.625);
  EXPECT_DOUBLE_EQ(table.probabilities(s0)[1], 0.5 * 0.625);
  EXPECT_DOUBLE_EQ(cost.average, 0.03);

  // No goal: penalised, and T keeps its samples.
  EXPECT_FALSE(ReinforcePath(table, {{s0, 1}}, false, 100, 100.0, cost, scheme));
  EXPECT_DOUBLE_EQ(table.probabilities(s0)[1], 0.75 * 0.3125);
  EXPECT_DOUBLE_EQ(cost.average, 0.03);
  EXPECT_EQ(cost.samples, 2);
}

TEST(Abtahi, EpisodeUpdatesOneAutomatonPerVisitOfEachAgent) {
  RunConfig config;
  config.max_steps = 5;
  AbtahiLearner learner(std::make_shared<ToyChainGame>(), config, 3, 0);
  for (int e = 0; e < 20; ++e) {
    const EpisodeMetrics m = learner.run_episode(e);
    ASSERT_GE(m.steps, 1);
    ASSERT_LE(m.steps, 5);
    EXPECT_EQ(m.la_updates, 2 * m.steps);
    EXPECT_LE(m.start_entropy, 1.0);
  }
}

TEST(Abtahi, RejectsSchemeParametersOutOfRange) {
  RunConfig config;
  config.a = 0.0;
  EXPECT_THROW(AbtahiLearner(MakeGG1(), config, 1, 0), UsageError);
}

// Statistical, fixed seeds: with L_R-I a = 0.05 and 2000 online episodes from
// (0 2), all of seeds 1..20 measured a greedy policy on a Nash path (both agents
// at their goals in 4 steps, no collision). The threshold 9 of 10 leaves room for
// a legitimate change of draw order without hiding a broken learner (an untrained
// uniform table fails: its greedy actions are all Left/lowest index).
TEST(Abtahi, GridGameOneGreedyPolicyReachesANashPathForMostSeeds) {
  const GamePtr game = MakeGG1();
  RunConfig config;
  config.a = 0.05;
  config.b = 0.0;
  int nash = 0;
  for (int seed = 1; seed <= 10; ++seed) {
    AbtahiLearner learner(game, config, seed, 0);
    for (int e = 0; e < 2000; ++e) learner.run_episode(e);
    nash += FollowsNashPath(*game, learner.greedy_policy()) ? 1 : 0;
  }
  EXPECT_GE(nash, 9);
}

}  // namespace
}  // namespace lamas
