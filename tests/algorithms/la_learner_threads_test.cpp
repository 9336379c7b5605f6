// A run whose steps are split over T threads (LaLearner::set_step_threads,
// `lamas train --threads-per-run T`) against the same run on one thread: every
// episode's metrics, K and the table after every episode must be the same to
// the last bit for T = 2 and 3. The tests force the split on small games
// (min_groups_per_thread = 1) so that every game, mode and agent count takes
// the threaded path, which the default threshold keeps for large steps only.
#include <gtest/gtest.h>

#include <memory>

#include "common/algorithms/la_learner.hpp"
#include "common/games/grid_games.hpp"
#include "common/games/registry.hpp"
#include "common/games/scaling_games.hpp"
#include "tests/algorithms/same_episode.hpp"

namespace lamas {
namespace {

const std::string kDeploy = LAMAS_DEPLOY_DIR;

void ExpectSameRunOnTwoAndThreeThreads(const GamePtr& game, const RunConfig& config, int episodes,
                                       const std::string& algorithm = "proposed") {
  const LaVariant variant = *LaVariantByName(algorithm);
  LaLearner one(game, config, variant, /*seed=*/5, /*run=*/1);
  ASSERT_EQ(one.step_threads(), 1);
  std::vector<std::unique_ptr<LaLearner>> split;
  for (int threads : {2, 3}) {
    split.push_back(std::make_unique<LaLearner>(game, config, variant, 5, 1));
    split.back()->set_step_threads(threads, /*min_groups_per_thread=*/1);
    ASSERT_EQ(split.back()->step_threads(), threads);
  }
  for (int e = 0; e < episodes; ++e) {
    const EpisodeMetrics a = one.run_episode(e);
    for (const auto& learner : split) {
      const int t = learner->step_threads();
      const EpisodeMetrics b = learner->run_episode(e);
      ASSERT_TRUE(SameEpisode(a, b)) << t << " threads, episode " << e;
      ASSERT_EQ(one.current_K(), learner->current_K()) << t << " threads, episode " << e;
      ASSERT_EQ(one.table().sha256(), learner->table().sha256()) << t << " threads, episode " << e;
    }
  }
  for (const auto& learner : split) EXPECT_EQ(one.steps_taken(), learner->steps_taken());
}

TEST(LaLearnerThreads, SplitStepsGiveIdenticalEpisodesAndTablesOnGG1WithMaximumDummies) {
  RunConfig config;  // proposed, maximum anchored dummies
  ExpectSameRunOnTwoAndThreeThreads(MakeGG1(), config, 60);
  ExpectSameRunOnTwoAndThreeThreads(MakeGG2(), config, 30, "stigmergy");
}

TEST(LaLearnerThreads, SplitStepsGiveIdenticalEpisodesAndTablesOnTheOpen8x8Grid) {
  RunConfig config;
  config.max_steps = 40;
  ExpectSameRunOnTwoAndThreeThreads(LoadGame(kDeploy + "/open8x8.grid"), config, 4);
}

TEST(LaLearnerThreads, SplitStepsGiveIdenticalEpisodesAndTablesWithWalkingDummies) {
  RunConfig config;
  config.dummy_mode = DummyMode::kWalking;  // groups meet, skip and restart
  ExpectSameRunOnTwoAndThreeThreads(MakeGG2(), config, 40);
  config.dummy_states = 12;
  ExpectSameRunOnTwoAndThreeThreads(MakeGG1(), config, 40);
}

TEST(LaLearnerThreads, SplitStepsGiveIdenticalEpisodesAndTablesWithGrowingKAndCumulativeRewards) {
  RunConfig config;
  config.K = 1.5;
  config.K_growth = 0.01;
  config.b = 0.005;  // L_R-eP
  ExpectSameRunOnTwoAndThreeThreads(MakeGG2(/*two_way=*/true), config, 40);
  config = RunConfig{};
  config.normalization = Normalization::kCumulative;
  ExpectSameRunOnTwoAndThreeThreads(MakeGG1(), config, 40);
}

// A game too large for the OutcomeCache takes the game's own sample in each thread.
TEST(LaLearnerThreads, SplitStepsGiveIdenticalEpisodesAndTablesOnAGridTooLargeForTheOutcomeCache) {
  const GamePtr grid = MakeCornerGrid(9, 2);
  ASSERT_FALSE(OutcomeCache::Build(*grid).has_value());
  RunConfig config;
  config.max_steps = 20;
  ExpectSameRunOnTwoAndThreeThreads(grid, config, 3);
}

TEST(LaLearnerThreads, SplitStepsGiveIdenticalEpisodesAndTablesWithThreeAgents) {
  RunConfig config;
  config.max_steps = 40;
  ExpectSameRunOnTwoAndThreeThreads(MakeCornerGrid(3, 3), config, 10);
}

// The default threshold: a step is split only where each thread gets enough
// dummy groups to pay for the hand-off; never more threads than asked.
TEST(LaLearnerThreads, SmallGamesStayOnOneThreadAndLargeOnesTakeTheThreadsAsked) {
  RunConfig config;
  LaLearner gg1(MakeGG1(), config, *LaVariantByName("proposed"), 1, 0);
  gg1.set_step_threads(2);
  EXPECT_EQ(gg1.step_threads(), 1);
  LaLearner grid(LoadGame(kDeploy + "/open8x8.grid"), config, *LaVariantByName("proposed"), 1, 0);
  grid.set_step_threads(2);
  EXPECT_EQ(grid.step_threads(), 2);
  grid.set_step_threads(1);
  EXPECT_EQ(grid.step_threads(), 1);
  LaLearner basic(MakeGG1(), config, *LaVariantByName("basic"), 1, 0);  // no dummies: nothing to split
  basic.set_step_threads(3, /*min_groups_per_thread=*/1);
  EXPECT_EQ(basic.step_threads(), 1);
}

}  // namespace
}  // namespace lamas
