// File: plan.hpp
// What `lamas reproduce` runs: the seed paper's section 7 as data.
// * Online experiments 1-10 (section 7.2.2, Figs. 8-18): agents start at (0 2),
//   R runs per curve, reward/collisions/entropy per episode, on GG1 and GG2.
// * Tables 1-2 (section 7.2.3): offline, random distinct starts, uniform
//   exploration for the Q learners, then the learned joint policy is tested from
//   (0 2) for a Nash path.
// The paper does not state the episodes per online run; 1000 at paper scale.
// Parameters the paper leaves open follow its own "best" setting (a = 0.05, K = 1,
// maximum dummies), which is also Experiment 10's, so curves with identical
// specifications are run once and shared (SpecKey).
//
// Example:
//   const Scale scale = ScaleByName("quick");
//   for (const Series& s : ExperimentSeries(FindExperiment(3), *MakeGG1(), scale)) ...
#pragma once

#include <string>
#include <vector>

#include "common/experiments/reproduce/curve_runner.hpp"

namespace lamas {

struct Scale {
  std::string name;
  int online_runs = 200;
  int online_episodes = 1000;
  int offline_trials = 100;
  int offline_episodes = 5000;
};

// "quick" | "paper"; throws UsageError naming --scale.
Scale ScaleByName(const std::string& name);

struct Series {
  std::string label;  // legend text, also the CSV column prefix
  LearnerSpec spec;
};

struct Experiment {
  int number = 0;         // 1..10
  std::string section;    // "7.2.2.1"
  std::string purpose;    // what the experiment studies
  std::string claim;      // the paper's claim, quoted briefly
  std::vector<Metric> metrics;  // plotted; a second one goes on a right-hand axis
  std::string parameters;       // how the curves are set up, for the report
};

const std::vector<Experiment>& OnlineExperiments();
// Throws ContractViolation for a number outside 1..10.
const Experiment& FindExperiment(int number);
// "8" .. "18": Experiment 10 is Fig. 17 on GG1 and Fig. 18 on GG2.
std::string FigureOf(const Experiment& experiment, const std::string& game_name);
std::vector<Series> ExperimentSeries(const Experiment& experiment, const MarkovGame& game,
                                     const Scale& scale);

// The paper's configuration of the proposed algorithm (Experiments 1, 7, 8, 10).
RunConfig PaperProposedConfig(const Scale& scale);
// The same with L_R-eP, b = a / 10 (the extra column; beyond the paper).
RunConfig LrepConfig(RunConfig config);

// Tables 1-2.
struct TableRow {
  std::string label;  // "Nash-Q / Single-Q"
  std::string agent1, agent2;  // rule names; agent2 empty for an LA algorithm
  double paper = 0;            // the seed paper's percentage
  double hw = -1;              // Hu & Wellman 2003's (Tables 11-12); < 0: none
  std::string hw_note;         // which H&W row it is
  bool extra = false;          // beyond the paper (not one of its four rows)
};

struct OfflineTable {
  int number = 1;      // 1: GG1, 2: GG2
  std::string game;    // "gg1" | "gg2"
  std::vector<TableRow> rows;
};

const std::vector<OfflineTable>& OfflineTables();
// Offline spec of one row (L_R-eP when `lrep`, for the LA rows).
LearnerSpec TableSpec(const TableRow& row, const Scale& scale, bool lrep = false);

}  // namespace lamas
