// The episode loop, per-agent composition, pairing and registry of the baselines.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "common/baselines/baseline_registry.hpp"
#include "common/baselines/nash_q_learner.hpp"
#include "common/baselines/paired_learner.hpp"
#include "common/baselines/single_q_learner.hpp"
#include "common/core/error.hpp"
#include "common/games/grid_games.hpp"
#include "tests/baselines/toy_chain_game.hpp"

namespace lamas {
namespace {

using testing::ToyChainGame;

std::string TrainedHash(Learner& learner, int episodes) {
  for (int e = 0; e < episodes; ++e) learner.run_episode(e);
  Sha256 sha;
  learner.hash_table(sha);
  return sha.hex_digest();
}

// In odd episodes the agents play the goal joint (1, 1), ending the episode at
// s1 after two steps; in even ones they never do and hit the 3-step limit.
TEST(EpisodeRunner, EndsAtTheGoalOrAfterMaxSteps) {
  RunConfig config;
  config.max_steps = 3;
  EpisodeRunner runner(std::make_shared<ToyChainGame>(), config, 1, 0);
  for (int e = 0; e < 6; ++e) {
    int ended = 0;
    const EpisodeMetrics m = runner.run(
        [&](StateId, std::uint64_t, std::span<int> joint) { joint[0] = joint[1] = e % 2; },
        [&](const StepView& v) { ended += v.ended ? 1 : 0; });
    EXPECT_EQ(m.steps, e % 2 == 1 ? 2 : 3) << "episode " << e;
    EXPECT_EQ(ended, e % 2) << "episode " << e;
    EXPECT_EQ(m.collisions, e % 2 == 1 ? 0 : 2);  // (0, 0) at s1 collides
  }
  EXPECT_EQ(runner.steps_taken(), 15u);
}

TEST(EpisodeRunner, RandomStartsComeFromTheGamesRandomStartStates) {
  RunConfig config;
  config.start = StartMode::kRandom;
  config.max_steps = 1;
  const GamePtr game = MakeGG1();
  const auto allowed = game->random_start_states();
  EpisodeRunner runner(game, config, 1, 0);
  std::set<StateId> seen;
  for (int e = 0; e < 500; ++e) {
    runner.run(
        [&](StateId s, std::uint64_t, std::span<int> joint) {
          seen.insert(s);
          joint[0] = joint[1] = 0;
        },
        [](const StepView&) {});
  }
  for (StateId s : seen) EXPECT_TRUE(std::count(allowed.begin(), allowed.end(), s)) << s;
  EXPECT_GT(seen.size(), allowed.size() / 2);  // 500 draws over 57 states
}

TEST(PairedLearner, SameRuleOnBothSidesIsBitIdenticalToTheJointLearner) {
  RunConfig config;
  config.alpha = 0.0;
  config.explore_uniform = true;
  config.start = StartMode::kRandom;
  const GamePtr game = MakeGG1();
  const auto paired = MakePairedLearner(game, config, 5, 2, "nash-q-first", "nash-q-first");
  const auto joint = MakeNashQLearner(game, config, 5, 2);
  EXPECT_EQ(TrainedHash(*paired, 50), TrainedHash(*joint, 50));
  EXPECT_EQ(paired->greedy_policy(), joint->greedy_policy());
}

TEST(PairedLearner, MixedRulesTrainAndCountTheirOwnUpdates) {
  RunConfig config;
  config.explore_uniform = true;
  const GamePtr game = MakeGG1();
  for (const char* other : {"nash-q-second", "nash-q-best", "nash-bargaining", "single-q"}) {
    const auto learner = MakePairedLearner(game, config, 1, 0, "nash-q", other);
    const EpisodeMetrics m = learner->run_episode(0);
    const int other_entries = std::string(other) == "single-q" ? 1 : 2;
    EXPECT_EQ(m.la_updates, (2 + other_entries) * m.steps) << other;
    EXPECT_GE(m.start_entropy, 0.0);
    EXPECT_LE(m.start_entropy, 1.0);  // two actions at (0 2)
  }
}

TEST(PairedLearner, RejectsUnknownNamesAndOtherPlayerCounts) {
  const RunConfig config;
  EXPECT_THROW(MakePairedLearner(MakeGG1(), config, 1, 0, "nash-q", "minimax-q"), UsageError);
  EXPECT_THROW(
      MakePairedLearner(std::make_shared<ToyChainGame>(3), config, 1, 0, "single-q", "single-q"),
      UsageError);
}

TEST(BaselineRegistry, EveryBaselineRunsAndIsAPureFunctionOfItsSeed) {
  AlgorithmRegistry registry;
  RegisterBaselines(registry);
  const GamePtr game = MakeGG1();
  RunConfig config;
  for (const char* name : {"nash-q", "nash-bargaining", "single-q", "abtahi"}) {
    const AlgorithmEntry* entry = registry.find(name);
    ASSERT_NE(entry, nullptr) << name;
    const auto a = entry->make(game, config, 7, 0);
    const auto b = entry->make(game, config, 7, 0);
    const auto c = entry->make(game, config, 8, 0);
    const std::string hash = TrainedHash(*a, 20);
    EXPECT_EQ(hash, TrainedHash(*b, 20)) << name;
    EXPECT_NE(hash, TrainedHash(*c, 20)) << name;
  }
}

TEST(SingleQ, WorksForAnyNumberOfAgents) {
  RunConfig config;
  config.max_steps = 10;
  const auto learner = MakeSingleQLearner(std::make_shared<ToyChainGame>(3), config, 1, 0);
  const EpisodeMetrics m = learner->run_episode(0);
  EXPECT_EQ(m.la_updates, 3 * m.steps);
  EXPECT_EQ(learner->greedy_policy().num_agents(), 3);
}

}  // namespace
}  // namespace lamas
