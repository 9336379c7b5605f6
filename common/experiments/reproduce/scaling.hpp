// File: scaling.hpp
// `lamas reproduce --experiment scaling` (issue 13): where the proposed method
// scales beyond the seed paper's 3x3 grids, and why. A ladder of games (GG1, GG2,
// 4x4, 5x5 and 6x6 two-agent corner grids, a 4x4 three-agent grid, a family of random
// 50-state general-sum games; scaling_games.hpp) times a set of learners (the
// proposed algorithm with anchored or walking dummies, L_R-I or L_R-eP, K fixed or
// growing; entropy-only; Nash-Q; Abtahi). Each (game, learner) cell is R
// independent runs; each run records
// * the exact NashConv of the greedy policy from the start state (evaluation.hpp)
//   at `checkpoints` evenly spaced episodes (and before the first);
// * for grid games, whether the greedy policy follows a Nash path after every
//   episode (nash_path.hpp);
// * the episodes and the learning time (thread CPU seconds, evaluation excluded)
//   until NashConv <= kSolvedNashConv, and until a Nash path, each reached and
//   kept to the end of the run (-1: never);
// * evidence of why: the fraction of automata moved off uniform ("touched",
//   dummy coverage), the fraction that are certain (max probability >= 0.99;
//   entropy collapse), the mean local entropy, LA updates per automaton, and
//   lock-in of the final policy (lock_in.hpp).
// Run r of a cell is a pure function of (game, learner, seed, r); the random
// family's run r plays its own game, drawn with seed `seed + r`. Results are
// identical for any thread count.
//
// Example:
//   ScalingResults results = RunScaling(ScalingScaleByName("quick"), /*seed=*/1, /*threads=*/2, false);
//   WriteScalingOutputs("out/scaling", results);
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "common/experiments/reproduce/curve_runner.hpp"

namespace lamas {

inline constexpr double kSolvedNashConv = 0.01;

struct ScalingGame {
  std::string name;       // "gg1", "grid5", "random50", ...
  std::string summary;    // for the report
  int episodes = 1000;    // per run
  bool grid = true;       // has a Nash path criterion (nash_path.hpp)
  std::function<GamePtr(std::uint64_t seed, int run)> make;  // the game of run `run`
};

struct ScalingVariant {
  std::string id;     // short, for CSV columns and tests: "anchored", "lrep", ...
  std::string label;  // legend text
  LearnerSpec spec;   // spec.config.episodes is set per game
};

struct ScalingScale {
  std::string name;  // quick | paper
  int runs = 30;
  int checkpoints = 20;
  std::vector<ScalingGame> games;
  std::vector<ScalingVariant> variants;
};

// "quick" | "paper"; throws UsageError naming --scale.
ScalingScale ScalingScaleByName(const std::string& name);

struct ScalingRun {
  std::vector<double> nash_conv;        // per checkpoint
  std::vector<double> touched;          // per checkpoint; empty for non-LA learners
  std::vector<double> certain;          // per checkpoint; empty for non-LA learners
  std::vector<double> general_entropy;  // per checkpoint (bits; 0 for non-LA learners)
  int episodes_to_solved = -1;          // NashConv <= kSolvedNashConv, reached and kept
  double seconds_to_solved = -1.0;
  int episodes_to_nash_path = -1;       // grid games
  double seconds_to_nash_path = -1.0;
  bool nash_path = false;               // final greedy policy
  double final_nash_conv = 0.0;
  bool locked = false;                  // final policy cycles on certain automata (grid games)
  double updates_per_automaton = 0.0;   // over the whole run
  double seconds = 0.0;                 // learning time of the run (thread CPU)
  int states = 0;                       // non-terminal states of the run's game
  int automata = 0;
};

struct ScalingCell {
  int game = 0;     // index into ScalingScale::games
  int variant = 0;  // index into ScalingScale::variants
  std::string skipped;  // non-empty: the learner refuses the game (the reason)
  std::vector<int> checkpoint_episodes;  // episodes learned at each checkpoint (0 first)
  std::vector<ScalingRun> runs;

  int solved() const;       // runs whose final NashConv <= kSolvedNashConv
  int nash_paths() const;   // runs whose final policy follows a Nash path
  int locked() const;
};

struct ScalingResults {
  ScalingScale scale;
  std::uint64_t seed = 1;
  int threads = 1;
  std::vector<ScalingCell> cells;  // game-major, then variant
  double wall_seconds = 0.0;
  double cpu_seconds = 0.0;
  double load_before = -1.0;
  double load_after = -1.0;

  const ScalingCell& cell(const std::string& game, const std::string& variant) const;
};

ScalingResults RunScaling(const ScalingScale& scale, std::uint64_t seed, int threads, bool progress);

// CSVs (per game: NashConv, entropy, certainty over episodes; per ladder metric:
// one row per game), summary.json with the figure list for plot_results.py, and
// every game of the ladder in a file format `lamas train --game` reads.
void WriteScalingOutputs(const std::string& dir, const ScalingResults& results);
std::string ScalingReportMarkdown(const ScalingResults& results, const std::string& figures_note);

}  // namespace lamas
