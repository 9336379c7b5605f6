#include "common/experiments/train_runner.hpp"

#include <gtest/gtest.h>

#include "common/core/error.hpp"
#include "common/experiments/train_outputs.hpp"
#include "common/games/grid_games.hpp"
#include "common/games/registry.hpp"

namespace lamas {
namespace {

TrainRequest Gg1Request(const std::string& algorithm, int runs, int episodes, int threads) {
  TrainRequest request;
  request.game = MakeGG1();
  request.config.algorithm = algorithm;
  request.config.episodes = episodes;
  request.config.a = 0.05;
  request.config.b = 0.0;
  request.config.K = 1.0;
  request.config.dummy_states = -1;
  request.seed = 1;
  request.runs = runs;
  request.threads = threads;
  return request;
}

// Everything but the timing figures.
std::string Deterministic(const TrainReport& report) {
  std::string text = EpisodesCsv(report);
  for (const RunOutcome& run : report.runs) text += run.table_sha256 + ";";
  return text;
}

TEST(TrainRunner, OutputIsByteIdenticalForEveryThreadCount) {
  const TrainReport one = RunTraining(Gg1Request("proposed", 4, 30, 1));
  const TrainReport two = RunTraining(Gg1Request("proposed", 4, 30, 2));
  const TrainReport three = RunTraining(Gg1Request("proposed", 4, 30, 3));
  EXPECT_EQ(Deterministic(one), Deterministic(two));
  EXPECT_EQ(Deterministic(one), Deterministic(three));
}

// The open 8x8 grid has enough dummy groups for the default threshold to split
// every step; judging (nash_after_episode, final policy) included.
TEST(TrainRunner, OutputIsByteIdenticalForEveryThreadsPerRunAloneAndCombinedWithThreads) {
  TrainRequest request = Gg1Request("proposed", 3, 2, 1);
  request.game = LoadGame(LAMAS_DEPLOY_DIR "/open8x8.grid");
  request.config.max_steps = 25;
  const TrainReport one = RunTraining(request);
  for (const auto& [threads, per_run] : {std::pair{1, 2}, std::pair{2, 2}, std::pair{3, 3}}) {
    request.threads = threads;
    request.threads_per_run = per_run;
    const TrainReport split = RunTraining(request);
    EXPECT_EQ(Deterministic(one), Deterministic(split)) << threads << " x " << per_run;
    for (std::size_t r = 0; r < one.runs.size(); ++r) {
      EXPECT_EQ(one.runs[r].nash_after_episode, split.runs[r].nash_after_episode);
      EXPECT_EQ(one.runs[r].nash_conv, split.runs[r].nash_conv);
    }
  }
}

TEST(TrainRunner, ThreadsTimesThreadsPerRunAboveTheLimitIsRefused) {
  TrainRequest request = Gg1Request("proposed", 1, 1, 16);
  request.threads_per_run = kMaxTrainThreads / 16 + 1;
  EXPECT_THROW(ValidateRequest(request), UsageError);
  request.threads_per_run = kMaxTrainThreads / 16;
  EXPECT_NO_THROW(ValidateRequest(request));
  request.threads_per_run = 0;
  EXPECT_THROW(ValidateRequest(request), UsageError);
}

TEST(TrainRunner, RunsDifferFromEachOther) {
  const TrainReport report = RunTraining(Gg1Request("proposed", 2, 20, 1));
  EXPECT_NE(report.runs[0].table_sha256, report.runs[1].table_sha256);
}

TEST(TrainRunner, EpisodesToNashIsWhenThePathIsReachedAndKept) {
  const TrainReport report = RunTraining(Gg1Request("proposed", 3, 300, 2));
  for (const RunOutcome& run : report.runs) {
    if (run.episodes_to_nash < 0) {
      EXPECT_FALSE(run.nash_after_episode.back());
      continue;
    }
    EXPECT_TRUE(run.nash_path);
    for (std::size_t e = run.episodes_to_nash - 1; e < run.nash_after_episode.size(); ++e) {
      EXPECT_TRUE(run.nash_after_episode[e]);
    }
    if (run.episodes_to_nash >= 2) {
      EXPECT_FALSE(run.nash_after_episode[run.episodes_to_nash - 2]);
    }
  }
}

TEST(TrainRunner, BadRequestsAreUsageErrors) {
  TrainRequest request = Gg1Request("proposed", 0, 10, 1);
  EXPECT_THROW(RunTraining(request), UsageError);
  request = Gg1Request("no-such-algorithm", 1, 10, 1);
  EXPECT_THROW(RunTraining(request), UsageError);
  request = Gg1Request("proposed", 1, 0, 1);
  EXPECT_THROW(RunTraining(request), UsageError);
}

TEST(TrainOutputs, SummaryHasTheKeysTheIssueAsksFor) {
  const TrainReport report = RunTraining(Gg1Request("proposed", 2, 10, 1));
  const std::string json = SummaryJson(report);
  for (const char* key : {"runs", "episodes", "nash_path_rate", "mean_nashconv", "mean_episodes_to_nash",
                          "la_updates", "la_updates_per_second", "peak_rss_bytes", "wall_seconds",
                          "table_sha256"}) {
    EXPECT_NE(json.find(std::string("\"") + key + "\":"), std::string::npos) << key;
  }
  EXPECT_NE(json.find(report.runs[0].table_sha256), std::string::npos);
}

// The issue's statistical claim, fixed seeds 1..20 (runs 0..19 of seed 1): on GG1
// `proposed` (a = 0.05, b = 0, K = 1, maximum dummies) reaches a Nash path in at
// least 75% of 20 runs within 1000 episodes, and in more runs than each of the
// three ablations on the same seeds.
TEST(PaperClaims, ProposedReachesANashPathInMostGG1RunsAndBeatsItsAblations) {
  auto rate = [](const std::string& algorithm) {
    const TrainReport report = RunTraining(Gg1Request(algorithm, 20, 1000, 2));
    int nash = 0;
    for (const RunOutcome& run : report.runs) nash += run.nash_path ? 1 : 0;
    return nash;
  };
  const int proposed = rate("proposed");
  EXPECT_GE(proposed, 15) << "proposed reached a Nash path in " << proposed << " of 20 runs";
  for (const char* ablation : {"basic", "stigmergy", "entropy"}) {
    const int other = rate(ablation);
    EXPECT_GT(proposed, other) << ablation << " reached " << other << " of 20, proposed " << proposed;
  }
}

}  // namespace
}  // namespace lamas
