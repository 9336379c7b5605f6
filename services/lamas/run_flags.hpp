// File: run_flags.hpp
// The flags that describe a training run, shared by `lamas train`, `lamas launch`
// and the networked services so that the same words mean the same run everywhere.
// The RunConfig flags come from its field table (common/algorithms/run_config.hpp):
// one flag per ConfigField, named after it, checked by it. RunFlags adds only
// what is not a RunConfig field: the game, the runs and threads (how many runs
// at once, and how many threads split each run's steps), the seed, and
// --scheme/--epsilon, which set b from a.
#pragma once

#include <CLI/CLI.hpp>
#include <map>
#include <string>

#include "common/experiments/train_runner.hpp"

namespace lamas {

struct RunFlags {
  std::string game = "gg1";
  // The text of each RunConfig flag given on the command line, by field name;
  // the others keep RunConfig's defaults.
  std::map<std::string, std::string> given;
  std::string runs = "1";
  std::string threads = "0";  // 0: every core
  std::string threads_per_run = "1";
  std::string seed = "1";
  std::string scheme;  // lri | lrp | lrep: sets b from a
  double epsilon = 0.1;
};

// Adds the flags to `command`; `with_runs` adds --runs, --threads and --threads-per-run.
void AddRunFlags(CLI::App& command, RunFlags& flags, bool with_runs);

// Resolves names and ranges; throws UsageError naming the flag (ParameterErrors
// of the engine name the parameter: FlagMessage gives the flag).
TrainRequest ToTrainRequest(const RunFlags& flags);
RunConfig ToRunConfig(const RunFlags& flags, const MarkovGame& game);
// The flags applied to RunConfig's defaults (b from --scheme), nothing resolved
// against a game: dummies 'max' stays 'max'.
RunConfig ConfigAsGiven(const RunFlags& flags);

// The flags given that the chosen algorithm does not read, one warning line
// each ("--dummies has no effect with --algorithm nash-q (used by: stigmergy proposed)").
std::vector<std::string> IgnoredFlagWarnings(const RunFlags& flags, const RunConfig& config);

// The command line that gives `config` - a flag for every field that is not
// its default - plus the game and seed: what `lamas launch` hands the referee.
std::vector<std::string> RunConfigArgs(const std::string& game, std::uint64_t seed, const RunConfig& config);

// --seed: 0 .. 2^64-1, nothing else. Throws UsageError naming `flag`.
std::uint64_t ParseSeed(const std::string& text, const std::string& flag = "--seed");

}  // namespace lamas
