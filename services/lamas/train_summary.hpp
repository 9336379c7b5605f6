// File: train_summary.hpp
// The short human summary `lamas train` (and `lamas launch`, launch_summary.hpp)
// prints on stdout when --json is not given: what ran, the Nash-path rate with
// its 95% Wilson interval, episodes to Nash (median, p10-p90), mean NashConv,
// speed, peak memory, where the outputs are.
//
//   gg1, proposed: 20 runs x 1000 episodes, seed 1 (a 0.05, b 0, K 1, dummies 55)
//   Nash path    18 of 20 runs (90%, 95% CI 70-97%)
//   ...
#pragma once

#include <cstdint>
#include <string>

#include "common/experiments/train_outputs.hpp"
#include "common/experiments/train_runner.hpp"

namespace lamas {

// The learning figures of a summary, from a TrainReport or read back from a
// summary.json (a networked run's).
struct SummaryFigures {
  TrainFigures figures;  // to_nash: only its size is read, with the median and p10-p90
  double wall_seconds = 0.0;
  std::string speed_context;  // e.g. "on 2 threads"
  std::int64_t peak_rss_bytes = 0;
  std::string memory_context;  // e.g. "(referee, the largest of 7 processes)"; "" for none
};

// "gg1, proposed: 20 runs x 1000 episodes, seed 1 (a 0.05, b 0, K 1, dummies 55)"
std::string SummaryHeadline(const TrainRequest& request, int runs);

// The Nash path, to Nash and NashConv lines (none when figures.runs == 0).
std::string SummaryLearningLines(const TrainFigures& figures);

// The learning lines, then the speed and memory lines.
std::string SummaryFigureLines(const SummaryFigures& figures);

// `name` padded to the summary's column of values ("Nash path    ").
std::string SummaryLabel(const std::string& name);

// `out`: the output directory ("" when none was written).
std::string HumanSummary(const TrainReport& report, const std::string& out);

}  // namespace lamas
