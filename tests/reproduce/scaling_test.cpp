// The scaling study's runner (scaling.hpp) on a trimmed scale: results do not
// depend on the thread count, the milestones agree with the traces, and a learner
// that refuses a game is reported, not run.
#include "common/experiments/reproduce/scaling.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "common/core/error.hpp"

namespace lamas {
namespace {

// GG1 and the 3-agent grid, the paper's configuration and Nash-Q, 3 short runs.
ScalingScale Trimmed() {
  ScalingScale scale = ScalingScaleByName("quick");
  std::vector<ScalingGame> games;
  for (ScalingGame& g : scale.games) {
    if (g.name == "gg1" || g.name == "grid4x3") games.push_back(g);
  }
  games[0].episodes = 60;
  games[1].episodes = 6;
  scale.games = games;
  std::vector<ScalingVariant> variants;
  for (ScalingVariant& v : scale.variants) {
    if (v.id == "anchored" || v.id == "nash-q") variants.push_back(v);
  }
  scale.variants = variants;
  scale.runs = 3;
  scale.checkpoints = 6;
  return scale;
}

TEST(ScalingRunner, ResultsAreIdenticalForOneAndTwoThreads) {
  const ScalingResults one = RunScaling(Trimmed(), /*seed=*/3, /*threads=*/1, false);
  const ScalingResults two = RunScaling(Trimmed(), /*seed=*/3, /*threads=*/2, false);
  ASSERT_EQ(one.cells.size(), two.cells.size());
  for (std::size_t c = 0; c < one.cells.size(); ++c) {
    ASSERT_EQ(one.cells[c].runs.size(), two.cells[c].runs.size());
    for (std::size_t r = 0; r < one.cells[c].runs.size(); ++r) {
      EXPECT_EQ(one.cells[c].runs[r].nash_conv, two.cells[c].runs[r].nash_conv);
      EXPECT_EQ(one.cells[c].runs[r].certain, two.cells[c].runs[r].certain);
      EXPECT_EQ(one.cells[c].runs[r].episodes_to_nash_path, two.cells[c].runs[r].episodes_to_nash_path);
    }
  }
}

TEST(ScalingRunner, MilestonesAgreeWithTheCheckpointTraces) {
  const ScalingResults results = RunScaling(Trimmed(), /*seed=*/1, /*threads=*/2, false);
  const ScalingCell& cell = results.cell("gg1", "anchored");
  ASSERT_EQ(cell.checkpoint_episodes, (std::vector<int>{0, 10, 20, 30, 40, 50, 60}));
  for (const ScalingRun& run : cell.runs) {
    ASSERT_EQ(run.nash_conv.size(), cell.checkpoint_episodes.size());
    EXPECT_EQ(run.final_nash_conv, run.nash_conv.back());
    if (run.episodes_to_solved < 0) {
      EXPECT_GT(run.final_nash_conv, kSolvedNashConv);
      continue;
    }
    // From the milestone on, every checkpoint is solved; the one before is not.
    for (std::size_t k = 0; k < cell.checkpoint_episodes.size(); ++k) {
      const bool after = cell.checkpoint_episodes[k] >= run.episodes_to_solved;
      if (after) EXPECT_LE(run.nash_conv[k], kSolvedNashConv);
    }
    if (run.episodes_to_solved > 0) {
      const std::size_t k = std::find(cell.checkpoint_episodes.begin(), cell.checkpoint_episodes.end(),
                                      run.episodes_to_solved) - cell.checkpoint_episodes.begin();
      EXPECT_GT(run.nash_conv.at(k - 1), kSolvedNashConv);
    }
    EXPECT_GE(run.seconds, run.seconds_to_solved);
  }
}

TEST(ScalingRunner, NashQOnThreeAgentsIsReportedAsNotApplicable) {
  const ScalingResults results = RunScaling(Trimmed(), /*seed=*/1, /*threads=*/2, false);
  const ScalingCell& cell = results.cell("grid4x3", "nash-q");
  EXPECT_TRUE(cell.runs.empty());
  EXPECT_NE(cell.skipped.find("two-player"), std::string::npos) << cell.skipped;
  EXPECT_EQ(results.cell("grid4x3", "anchored").runs.size(), 3u);
}

TEST(ScalingScale, UnknownScaleIsAUsageError) { EXPECT_THROW(ScalingScaleByName("huge"), UsageError); }

}  // namespace
}  // namespace lamas
