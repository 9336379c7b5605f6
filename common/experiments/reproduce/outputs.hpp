// File: outputs.hpp
// The machine-readable outputs of `lamas reproduce`, all in one directory:
// * expNN_<game>.csv: a row per episode; per plotted curve and metric the mean
//   over runs and its 95% CI, columns "<label> <metric> mean|lo|hi" (Exp 1 also
//   writes exp01_lrep_<game>.csv, the L_R-eP ablation);
// * tableN_<game>.csv: the Tables 1-2 rows, ours beside the published numbers;
// * speed.csv: episodes to a Nash path per algorithm and game;
// * summary.json: the scale, timing, every curve's scalars, the verdicts, and the
//   figure list scripts/plot_results.py draws from (file, csv, axes, columns).
//
// Example:
//   WriteOutputs("results/quick", results);
#pragma once

#include <string>

#include "common/experiments/reproduce/executor.hpp"

namespace lamas {

// "exp03_gg1.csv"; `lrep` gives the Experiment-1 L_R-eP file.
std::string FigureCsvName(const FigureData& figure, bool lrep = false);
std::string FigureCsv(const FigureData& figure, const Results& results);
std::string ReproduceSummaryJson(const Results& results);

// Writes every CSV and summary.json; throws UsageError when `dir` cannot be written.
void WriteOutputs(const std::string& dir, const Results& results);

// Writes `text` to dir/name; throws UsageError naming the file on failure.
// "%.6g": the CSVs' number format.
std::string ShortNumber(double value);

void WriteTextFile(const std::string& dir, const std::string& name, const std::string& text);

}  // namespace lamas
