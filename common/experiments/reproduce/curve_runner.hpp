// File: curve_runner.hpp
// One curve of a reproduction figure or one row of Tables 1-2: R independent runs
// of one learner specification on one game, reduced to per-episode means with 95%
// confidence intervals and to per-run scalars (episodes to a Nash path, the final
// Nash-path verdict, late reward, lock-in). Runs go to a thread pool in the same
// pattern as RunTraining; run r is a pure function of (game, spec, seed, r) and is
// stored by index, so every result is identical for any thread count.
//
// A spec names either one registered algorithm (the LA algorithms and the
// baselines) or, for the Tables' mixed pairings, one rule per agent
// (MakePairedLearner: "single-q", "nash-q-first", ...).
//
// Example:
//   LearnerSpec spec{"proposed", "", config};
//   CurveResult curve = RunCurve({MakeGG1(), spec, /*seed=*/1, /*runs=*/200}, /*threads=*/2);
//   double late = curve.runs[0].late_reward;
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "common/algorithms/learner.hpp"
#include "common/eval/policy.hpp"

namespace lamas {

class ProgressBar;

// The fraction of a run's last episodes that "late" figures average over.
inline constexpr double kLateFraction = 0.2;

struct LearnerSpec {
  std::string algorithm;  // registry name, or agent 1's rule when `agent2` is set
  std::string agent2;     // non-empty: a paired learner, agent 2's rule
  RunConfig config;
};

// Every field that changes a run, as text: equal keys mean identical runs.
std::string SpecKey(const std::string& game_name, const LearnerSpec& spec);

// Throws UsageError for an unknown algorithm or rule name.
std::unique_ptr<Learner> MakeSpecLearner(GamePtr game, const LearnerSpec& spec, std::uint64_t seed,
                                         int run);

// The per-episode quantities a figure can plot.
enum class Metric { kReward1, kCollisions, kStartEntropy, kGeneralEntropy, kNashRate, kSteps };
inline constexpr int kNumMetrics = 6;
// "reward_1", "collisions", "start_entropy", "general_entropy", "nash_rate", "steps".
const char* MetricName(Metric metric);

struct SeriesStats {
  std::vector<double> mean, lo, hi;  // per episode, over runs
};

struct RunRecord {
  int episodes_to_nash = -1;  // -1: never reached and kept (or not tracked)
  bool nash_path = false;     // the final greedy policy follows a Nash path
  double nash_conv = 0.0;
  bool cycles = false;  // see lock_in.hpp
  bool locked = false;
  std::vector<StateId> cycle;  // the greedy rollout's loop, when it cycles
  double late_reward = 0.0;  // agent 1, mean over the last kLateFraction of episodes
  double mean_reward = 0.0;  // agent 1, mean over all episodes
  double late_collisions = 0.0;
  double mean_collisions = 0.0;
  JointPolicy final_policy;
};

struct CurveJob {
  GamePtr game;
  LearnerSpec spec;
  std::uint64_t seed = 1;
  int runs = 1;
  bool track_nash = true;  // judge the greedy policy after every episode
};

struct CurveResult {
  std::array<SeriesStats, kNumMetrics> series;
  std::vector<RunRecord> runs;
  double run_seconds = 0.0;  // the runs' time summed over threads: the curve's cost

  const SeriesStats& of(Metric metric) const { return series[static_cast<int>(metric)]; }
  int nash_paths() const;  // runs whose final policy follows a Nash path
  int locked_runs() const;
  std::vector<double> late_rewards() const;
  std::vector<double> mean_rewards() const;
  std::vector<double> mean_collisions() const;
  std::vector<double> late_collisions() const;
};

// `progress` (may be nullptr) advances once per finished run.
CurveResult RunCurve(const CurveJob& job, int threads, ProgressBar* progress = nullptr);
// All runs of all jobs on one pool of `threads`; results in job order.
std::vector<CurveResult> RunCurves(const std::vector<CurveJob>& jobs, int threads,
                                   ProgressBar* progress = nullptr);

}  // namespace lamas
