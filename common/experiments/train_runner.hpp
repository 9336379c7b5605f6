// File: train_runner.hpp
// Runs R independent runs of one algorithm on one game, on T threads, each run's
// steps split over threads_per_run more (so T x threads_per_run threads in all).
// Run r is a pure function of (game, config, seed, r) (design S7), and results
// are stored by run index, so every output is byte-identical for any thread count.
//
// After every episode the runner judges the learner's greedy policy with
// FollowsNashPath, which gives `episodes_to_nash`: the number of episodes after
// which the greedy policy first follows a Nash path and keeps following it until
// the end of the run.
//
// Example:
//   TrainRequest request{LoadGame("gg1"), config, /*seed=*/1, /*runs=*/200, /*threads=*/2};
//   TrainReport report = RunTraining(request);
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "common/algorithms/learner.hpp"

namespace lamas {

// The most threads a request may use: threads x threads_per_run.
inline constexpr int kMaxTrainThreads = 256;

struct TrainRequest {
  GamePtr game;
  RunConfig config;
  std::uint64_t seed = 1;
  int runs = 1;
  int threads = 1;           // runs at once
  int threads_per_run = 1;   // threads splitting each run's steps (Learner::set_threads_per_run)
  bool track_nash = true;  // judge the greedy policy after every episode
  bool progress = false;   // draw a progress bar on stderr
  // When set and true, runs stop between episodes; the report keeps the runs
  // 0..k-1 that had finished (a prefix, so `--runs k` reproduces them).
  const std::atomic<bool>* stop = nullptr;
};

struct RunOutcome {
  std::vector<EpisodeMetrics> episodes;
  std::vector<std::uint8_t> nash_after_episode;  // per episode, when tracked
  JointPolicy final_policy;
  bool nash_path = false;
  double nash_conv = 0.0;
  int episodes_to_nash = -1;  // -1: never reached (or not kept)
  std::string table_sha256;
  std::int64_t la_updates = 0;
};

struct TrainReport {
  TrainRequest request;
  std::vector<RunOutcome> runs;
  double wall_seconds = 0.0;
  std::int64_t peak_rss_bytes = 0;
  bool interrupted = false;  // request.stop ended it: runs holds the finished prefix
};

// Throws UsageError naming both flags when threads x threads_per_run exceeds kMaxTrainThreads.
void CheckTotalThreads(int threads, int threads_per_run);
// Throws UsageError for out-of-range request parameters.
void ValidateRequest(const TrainRequest& request);
TrainReport RunTraining(const TrainRequest& request);
RunOutcome RunOne(const TrainRequest& request, int run);

// Shared by the single-run paths (in-process and networked): judges a final policy.
void JudgeFinalPolicy(const MarkovGame& game, RunOutcome& outcome);

}  // namespace lamas
