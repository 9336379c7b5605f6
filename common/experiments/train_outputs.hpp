// File: train_outputs.hpp
// What `lamas train` writes: DIR/episodes.csv (a row per run and episode with the
// design-S9 metrics), DIR/summary.json, DIR/policy.txt (the learned greedy joint
// policy of run 0, an ASCII board per state for grid games) and DIR/policy.tsv (the
// same policy in a form `lamas evaluate` reads back).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "common/experiments/train_runner.hpp"

namespace lamas {

// The figures of a finished training, computed once for summary.json and the
// human summary of `lamas train`.
struct TrainFigures {
  int runs = 0;
  int nash_runs = 0;             // runs whose final greedy policy follows a Nash path
  double mean_nashconv = 0.0;
  std::vector<double> to_nash;   // episodes to Nash of the runs that reached one
  double mean_to_nash = 0.0, median_to_nash = 0.0, p10_to_nash = 0.0, p90_to_nash = 0.0;
  std::int64_t la_updates = 0;
  double la_updates_per_second = 0.0;
};
TrainFigures ComputeFigures(const TrainReport& report);

// The run configuration as a JSON object, one key per ConfigField (its name):
// numbers as given, choices and text quoted, switches as booleans.
std::string ConfigJson(const RunConfig& config);

// Creates `dir` and writes and removes a file in it, so that a run whose
// outputs could not be written is refused before it computes anything.
// Throws UsageError naming `flag`.
void ProveWritable(const std::string& dir, const std::string& flag = "--out");

// The summary object; `extra_json` (already-serialised "key":value pairs without
// braces) is appended, for callers such as `lamas launch` that add figures.
std::string SummaryJson(const TrainReport& report, const std::string& extra_json = "");

std::string EpisodesCsv(const TrainReport& report);
// policy.txt draws at most this many state boards unless `full_policy`.
inline constexpr std::size_t kPolicyBoards = 64;

// summary.json is SummaryJson indented. Throws UsageError when the directory
// cannot be created or written.
void WriteTrainOutputs(const std::string& dir, const TrainReport& report,
                       const std::string& extra_json = "", bool full_policy = false);

}  // namespace lamas
