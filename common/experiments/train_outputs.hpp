// File: train_outputs.hpp
// What `lamas train` writes: DIR/episodes.csv (a row per run and episode with the
// design-S9 metrics), DIR/summary.json, DIR/policy.txt (the learned greedy joint
// policy of run 0, an ASCII board per state for grid games) and DIR/policy.tsv (the
// same policy in a form `lamas evaluate` reads back).
#pragma once

#include <string>

#include "common/experiments/train_runner.hpp"

namespace lamas {

// The summary object; `extra_json` (already-serialised "key":value pairs without
// braces) is appended, for callers such as `lamas launch` that add figures.
std::string SummaryJson(const TrainReport& report, const std::string& extra_json = "");

std::string EpisodesCsv(const TrainReport& report);
// Throws UsageError when the directory cannot be created or written.
void WriteTrainOutputs(const std::string& dir, const TrainReport& report,
                       const std::string& extra_json = "");

}  // namespace lamas
