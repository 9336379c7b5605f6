// File: reproduce.hpp
// `lamas reproduce`: reruns the seed paper's section-7 evaluation (executor.hpp),
// writes the CSVs and summary.json (outputs.hpp), draws the PNG figures with
// scripts/plot_results.py (python3 + matplotlib; when either is missing, one
// warning line and no figures, never a failure) and writes report.md.
//
// Example:
//   ReproduceRequest request;
//   request.experiment = "all";  request.scale = "quick";  request.out = "results/quick";
//   Results results = Reproduce(request);
#pragma once

#include <cstdint>
#include <string>

#include "common/experiments/reproduce/executor.hpp"
#include "common/experiments/reproduce/scaling.hpp"

namespace lamas {

struct ReproduceRequest {
  std::string experiment = "all";  // 1..10 | table1 | table2 | all | scaling (ReproduceScaling)
  std::string scale = "quick";     // quick | paper
  std::string out;                 // required
  int threads = 0;                 // 0: every core
  std::uint64_t seed = 1;
  bool quiet = false;              // no progress bar, no messages
  bool progress = false;           // draw the progress bar (the caller checks for a terminal)
  std::string plot_script;         // empty: $LAMAS_PLOT_SCRIPT, else the source tree's script
};

// Throws UsageError for a bad selection, scale, thread count or output directory.
Results Reproduce(const ReproduceRequest& request);
// The scaling study (scaling.hpp) into request.out; request.experiment is ignored.
ScalingResults ReproduceScaling(const ReproduceRequest& request);

// Runs the plot script on `dir`; returns "" when the figures were drawn, else a
// one-line reason they were skipped.
std::string DrawFigures(const std::string& dir, const std::string& script);
std::string DefaultPlotScript();

}  // namespace lamas
