// File: presentation.hpp
// Names and labels shared by the CSVs, summary.json, the report and the plot
// script: figure files ("fig08_gg1.png"), axis labels worded like the paper's
// ("Episode" vs "Reward of agent 1"), CSV column prefixes, and the rows of the
// Tables 1-2 and speed CSVs.
//
// Example:
//   FigureSpec spec = MakeFigureSpec(figure, /*lrep=*/false);  // spec.file == "fig08_gg1.png"
#pragma once

#include <string>
#include <vector>

#include "common/experiments/reproduce/claims.hpp"

namespace lamas {

// "GG1" for "gg1", "GG2" for "gg2" (the paper's names); another name as it is.
std::string GameLabel(const std::string& game);

// "Reward of agent 1", "Number of collisions", ...
std::string AxisLabel(Metric metric);
// "<label> <metric>", commas replaced so that the CSV stays parseable.
std::string ColumnPrefix(const std::string& label, Metric metric);

// The values a metric can take in one episode of `game` capped at `max_steps`
// steps: the plot clips confidence bands to it. The reward range holds for the
// grid games, whose only positive reward (the goal's) ends the episode.
struct MetricRange {
  double lo = 0.0, hi = 0.0;
};
MetricRange PossibleRange(Metric metric, const MarkovGame& game, int max_steps);

struct FigureSpec {
  std::string figure;  // "8"
  std::string file;    // "fig08_gg1.png"; "fig08_lrep_gg1.png" for the L_R-eP ablation
  std::string title;
  std::string y_label, y2_label;  // y2 empty for one metric
  MetricRange y_range, y2_range;
};
FigureSpec MakeFigureSpec(const FigureData& figure, bool lrep);

std::string TableCsvName(const TableData& table);  // "table1_gg1.csv"
std::string TableCsv(const TableData& table, const Results& results);

// One distinct online curve: its game, a label naming the experiment, its speed.
struct SpeedRow {
  std::string game;
  std::string label;  // "Exp 1: proposed"
  const CurveResult* curve = nullptr;
  Speed speed;
};
std::vector<SpeedRow> SpeedRows(const Results& results);
std::string SpeedCsv(const Results& results);

}  // namespace lamas
