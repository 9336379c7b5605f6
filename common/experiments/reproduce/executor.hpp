// File: executor.hpp
// Runs a selection of the plan (experiments 1-10, Tables 1-2) at one scale. Every
// distinct learner specification is run once (SpecKey) and shared by all the
// figures and tables that use it, e.g. Experiment 3 and 5 share runs, and the
// paper's proposed configuration serves Experiments 1, 3, 4, 7, 8, 9 and 10.
// Experiment 1 also runs the beyond-the-paper L_R-eP ablation, and each table its
// L_R-eP column for the learning-automata row.
//
// Example:
//   Results results = RunSelection(ParseSelection("all"), ScaleByName("quick"),
//                                  /*seed=*/1, /*threads=*/2, /*progress=*/true);
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "common/experiments/reproduce/plan.hpp"

namespace lamas {

struct Selection {
  std::vector<int> experiments;  // 1..10, ascending
  std::vector<int> tables;       // 1, 2
};

// "1".."10" | "table1" | "table2" | "all"; throws UsageError naming --experiment.
Selection ParseSelection(const std::string& text);

struct PlottedSeries {
  Series series;
  std::string key;  // into Results::curves
};

// One experiment on one game: one figure (or the L_R-eP ablation).
struct FigureData {
  const Experiment* experiment = nullptr;
  GamePtr game;
  std::vector<PlottedSeries> series;
};

struct TableRowData {
  const TableRow* row = nullptr;
  std::string key;
  std::string lrep_key;  // LA rows only
};

struct TableData {
  const OfflineTable* table = nullptr;
  GamePtr game;
  std::vector<TableRowData> rows;
};

struct Results {
  Scale scale;
  std::uint64_t seed = 1;
  int threads = 1;
  std::map<std::string, CurveResult> curves;
  std::vector<FigureData> figures;
  std::vector<FigureData> lrep_ablation;  // Experiment 1 with b = a / 10, per game
  std::vector<TableData> tables;
  double wall_seconds = 0.0;
  double cpu_seconds = 0.0;     // this process, user + system
  // 1-minute load averages before and after the runs: other work on the machine.
  double load_before = -1.0;
  double load_after = -1.0;

  const CurveResult& curve(const std::string& key) const;
};

GamePtr GameByName(const std::string& name);  // "gg1" | "gg2"

// This process's CPU seconds (user + system), and the 1-minute load average (-1
// when unknown): the cost and the machine's other work, for the reports.
double CpuSeconds();
double LoadAverage();

Results RunSelection(const Selection& selection, const Scale& scale, std::uint64_t seed, int threads,
                     bool progress);

}  // namespace lamas
