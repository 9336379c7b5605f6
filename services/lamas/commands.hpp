// File: commands.hpp
// The `lamas` subcommands. Each Add*Command registers its CLI11 subcommand and the
// callback that runs it; callbacks throw UsageError for bad input, which `main`
// turns into one line on stderr and exit code 2.
#pragma once

#include <CLI/CLI.hpp>

namespace lamas {

// Thrown by a command stopped by SIGINT or SIGTERM once it has said what it
// kept; `main` exits with 128 + signal.
struct Interrupted {
  int signal;
};

void AddTrainCommand(CLI::App& app);
void AddEvaluateCommand(CLI::App& app);
void AddGamesCommands(CLI::App& app);
// `lamas simulate` (simulate_command.cpp; built with the networked system).
void AddSimulateCommand(CLI::App& app);

}  // namespace lamas
