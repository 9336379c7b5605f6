// Async mode keeps the in-process engine's learning quality within
// statistical noise (issue 4, Modes): over N seeds, the share of GG1 runs whose
// final greedy policy follows a Nash path (`nash_path_rate` of a one-run
// summary) under `lamas launch --mode async --walkers 2` is compared with
// `lamas train --runs 1` on the same seeds and flags.
//
// Tolerance: 2.5 standard errors of the difference of two rates of N runs at
// the in-process rate p = 0.86 (measured over 100 runs, docs/dds-figures.md):
// 2.5 * sqrt(2 p (1 - p) / N), i.e. 0.27 for N = 20 (LAMAS_NET_ASYNC_RUNS=20,
// the comparison recorded in docs/dds-figures.md). CI runs N = 6, where no
// useful tolerance is free of false alarms, so it checks only that async
// learning is not broken: at least one of the 6 runs ends on a Nash path
// (a working async mode misses all 6 with probability < 1%).
//
// The same comparison under deploy/profiles/lossy-10.xml (every process drops
// 10% of the DATA, HEARTBEAT and ACKNACK messages it sends): async runs still
// complete, and their rate is held to the same tolerance (issue 10, item 6).
// A lossy run is 2-15 times slower (one that learns late plays 150 episodes of
// up to 100 steps at about 40 steps/s: up to 6 minutes), so CI runs N = 3 of
// them, at the same time (each a run of its own name on the test's domain;
// lossy runs wait on repairs, not on the CPU): a working async mode misses all
// 3 with probability < 1% too (0.14^3).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <future>
#include <vector>

#include "tests/net/net_support.hpp"

namespace lamas::protocol {}
namespace lamas::net::testing {
using namespace lamas::protocol;  // NOLINT: the roles are built on the protocol core
namespace {

using lamas::testing::JsonField;

constexpr int kEpisodes = 150;
constexpr double kInProcessRate = 0.86;

// LAMAS_NET_ASYNC_RUNS, or `ci_runs` when it is not set.
int Runs(int ci_runs) {
  const char* runs = std::getenv("LAMAS_NET_ASYNC_RUNS");
  return runs != nullptr ? std::max(1, std::atoi(runs)) : ci_runs;
}

bool OnNashPath(const std::string& summary) { return JsonField(summary, "nash_path_rate") == "1"; }

// `lamas launch --mode async --walkers 2 LAUNCH_FLAGS` on seeds 1..runs, at
// most `at_once` launches at a time; their results in seed order.
std::vector<lamas::testing::CommandResult> AsyncLaunches(const std::string& launch_flags, int runs, int at_once) {
  std::vector<lamas::testing::CommandResult> results;
  for (int first = 1; first <= runs; first += at_once) {
    std::vector<std::future<lamas::testing::CommandResult>> wave;
    for (int seed = first; seed < first + at_once && seed <= runs; ++seed) {
      const std::string flags = QuickRunFlags(kEpisodes, seed) + " --mode async --walkers 2" + launch_flags;
      wave.push_back(std::async(std::launch::async, [flags] { return Launch(flags); }));
    }
    for (auto& launch : wave) results.push_back(launch.get());
  }
  return results;
}

// The async launches against `lamas train` on seeds 1..Runs(ci_runs), held to
// the tolerance above.
void ExpectAsyncRateWithinToleranceOfInProcess(const std::string& launch_flags, int ci_runs, int at_once) {
  const int runs = Runs(ci_runs);
  const std::vector<lamas::testing::CommandResult> launches = AsyncLaunches(launch_flags, runs, at_once);
  int async_hits = 0, in_process_hits = 0;
  for (int seed = 1; seed <= runs; ++seed) {
    const auto& launch = launches[seed - 1];
    ASSERT_EQ(launch.exit_code, 0) << "seed " << seed << ": " << launch.err;
    ASSERT_EQ(JsonField(launch.out, "store_rejected"), "0");
    async_hits += OnNashPath(launch.out) ? 1 : 0;
    in_process_hits += OnNashPath(TrainSummary(QuickRunFlags(kEpisodes, seed))) ? 1 : 0;
  }
  const double async_rate = static_cast<double>(async_hits) / runs;
  const double in_process_rate = static_cast<double>(in_process_hits) / runs;
  const double tolerance = 2.5 * std::sqrt(2 * kInProcessRate * (1 - kInProcessRate) / runs);
  ::testing::Test::RecordProperty("async_nash_path_rate", std::to_string(async_rate));
  ::testing::Test::RecordProperty("in_process_nash_path_rate", std::to_string(in_process_rate));
  std::cout << runs << " runs x " << kEpisodes << " episodes: async " << async_hits << ", in process "
            << in_process_hits << " on a Nash path; tolerance " << tolerance << "\n";
  if (runs >= 20) {
    EXPECT_GE(async_rate, in_process_rate - tolerance);
  } else {
    EXPECT_GE(async_hits, 1) << "async learning reached no Nash path in " << runs << " runs";
  }
}

TEST(AsyncQuality, AsyncNashPathRateOnGg1IsWithinToleranceOfInProcessOnTheSameSeeds) {
  ExpectAsyncRateWithinToleranceOfInProcess("", /*ci_runs=*/6, /*at_once=*/1);
}

TEST(AsyncQuality, AsyncRunsUnderTenPercentLossCompleteWithinToleranceOfInProcessOnTheSameSeeds) {
  ExpectAsyncRateWithinToleranceOfInProcess(" --dds-profile " + std::string(LAMAS_SOURCE_DIR) +
                                            "/deploy/profiles/lossy-10.xml",
                                            /*ci_runs=*/3, /*at_once=*/3);
}

}  // namespace
}  // namespace lamas::net::testing
