// File: run_flags.hpp
// The flags that describe a training run, shared by `lamas train`, `lamas launch`
// and the networked services so that the same words mean the same run everywhere.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "common/experiments/train_runner.hpp"

namespace lamas {

struct RunFlags {
  std::string game = "gg1";
  std::string algorithm = "proposed";
  int episodes = 1000;
  int runs = 1;
  std::uint64_t seed = 1;
  double a = 0.05;
  double b = 0.0;
  std::string scheme;  // lri | lrp | lrep: sets b from a
  double epsilon = 0.1;
  double K = 1.0;
  double K_growth = 0.0;
  std::string dummies = "max";
  std::string dummy_mode = "anchored";
  std::string normalization = "immediate";
  std::string start = "fixed";
  int max_steps = 100;
  int threads = 0;  // 0: every core
  // Baselines.
  double alpha = 0.1;
  double gamma = 0.99;
  double q_epsilon = 0.1;
  bool explore_uniform = false;
  std::string nash_selection = "first";
  double disagreement = 0.0;
};

// Adds the flags to `command`; `with_runs` adds --runs and --threads.
void AddRunFlags(CLI::App& command, RunFlags& flags, bool with_runs);

// Resolves names and ranges; throws UsageError naming the flag.
TrainRequest ToTrainRequest(const RunFlags& flags);
RunConfig ToRunConfig(const RunFlags& flags, const MarkovGame& game);

}  // namespace lamas
