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
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include "tests/net/net_support.hpp"

namespace lamas::protocol {}
namespace lamas::net::testing {
using namespace lamas::protocol;  // NOLINT: the roles are built on the protocol core
namespace {

using lamas::testing::JsonField;

constexpr int kEpisodes = 150;
constexpr double kInProcessRate = 0.86;

int Runs() {
  const char* runs = std::getenv("LAMAS_NET_ASYNC_RUNS");
  return runs != nullptr ? std::max(1, std::atoi(runs)) : 6;
}

bool OnNashPath(const std::string& summary) { return JsonField(summary, "nash_path_rate") == "1"; }

TEST(AsyncQuality, AsyncNashPathRateOnGg1IsWithinToleranceOfInProcessOnTheSameSeeds) {
  const int runs = Runs();
  int async_hits = 0, in_process_hits = 0;
  for (int seed = 1; seed <= runs; ++seed) {
    const std::string flags = QuickRunFlags(kEpisodes, seed);
    const auto launch = Launch(flags + " --mode async --walkers 2");
    ASSERT_EQ(launch.exit_code, 0) << launch.err;
    ASSERT_EQ(JsonField(launch.out, "store_rejected"), "0");
    async_hits += OnNashPath(launch.out) ? 1 : 0;
    in_process_hits += OnNashPath(TrainSummary(flags)) ? 1 : 0;
  }
  const double async_rate = static_cast<double>(async_hits) / runs;
  const double in_process_rate = static_cast<double>(in_process_hits) / runs;
  const double tolerance = 2.5 * std::sqrt(2 * kInProcessRate * (1 - kInProcessRate) / runs);
  RecordProperty("async_nash_path_rate", std::to_string(async_rate));
  RecordProperty("in_process_nash_path_rate", std::to_string(in_process_rate));
  std::cout << runs << " runs x " << kEpisodes << " episodes: async " << async_hits << ", in process "
            << in_process_hits << " on a Nash path; tolerance " << tolerance << "\n";
  if (runs >= 20) {
    EXPECT_GE(async_rate, in_process_rate - tolerance);
  } else {
    EXPECT_GE(async_hits, 1) << "async learning reached no Nash path in " << runs << " runs";
  }
}

}  // namespace
}  // namespace lamas::net::testing
