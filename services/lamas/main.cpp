// lamas: learning automata for Markov games, with stigmergy and entropy.
#include <CLI/CLI.hpp>
#include <iostream>

#include "common/core/error.hpp"
#include "services/lamas/commands.hpp"
#ifdef LAMAS_WITH_DDS
#include "services/lamas/launch_command.hpp"
#endif
#include "services/lamas/reproduce_command.hpp"

int main(int argc, char** argv) {
  CLI::App app{"lamas: learning automata for Markov games, sped up by stigmergy and entropy"};
  app.require_subcommand(1);
  lamas::AddTrainCommand(app);
  lamas::AddEvaluateCommand(app);
  lamas::AddGamesCommands(app);
#ifdef LAMAS_WITH_DDS
  lamas::AddLaunchCommand(app);
  lamas::AddMonitorCommand(app);
  lamas::AddSimulateCommand(app);
#endif
  lamas::AddReproduceCommand(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "lamas: " << e.what() << " (see lamas --help)\n";
    return lamas::kUsageExitCode;
  } catch (const lamas::UsageError& e) {
    std::cerr << "lamas: " << e.what() << "\n";
    return lamas::kUsageExitCode;
  } catch (const std::exception& e) {
    std::cerr << "lamas: internal error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
