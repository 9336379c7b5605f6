// lamas: learning automata for Markov games, with stigmergy and entropy.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <iostream>
#include <optional>

#include "common/algorithms/run_config.hpp"
#include "common/core/error.hpp"
#include "services/lamas/cli_words.hpp"
#include "services/lamas/commands.hpp"
#ifdef LAMAS_WITH_DDS
#include "services/lamas/launch_command.hpp"
#endif
#include "services/lamas/reproduce_command.hpp"

namespace {

std::vector<std::string> CommandNames(const CLI::App& app) {
  std::vector<std::string> names = {"help"};
  for (const CLI::App* command : app.get_subcommands([](const CLI::App*) { return true; })) {
    names.push_back(command->get_name());
  }
  return names;
}

// `lamas help [COMMAND]`, and a first word that is no command; nullopt: parse.
std::optional<int> BeforeParse(CLI::App& app, const std::vector<std::string>& args) {
  if (args.empty() || args[0].empty() || args[0][0] == '-') return std::nullopt;
  const std::vector<std::string> names = CommandNames(app);
  if (args[0] == "help") {
    const bool known = args.size() > 1 && std::find(names.begin(), names.end(), args[1]) != names.end();
    std::cout << (known && args[1] != "help" ? app.get_subcommand(args[1])->help() : app.help());
    return 0;
  }
  if (std::find(names.begin(), names.end(), args[0]) != names.end()) return std::nullopt;
  const std::string near = lamas::Nearest(args[0], names);
  std::cerr << "lamas: unknown command '" << args[0] << "'" << (near.empty() ? "" : " (did you mean " + near + "?)")
            << " (see lamas help)\n";
  return lamas::kUsageExitCode;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"lamas: learning automata for Markov games, sped up by stigmergy and entropy", "lamas"};
  app.set_version_flag("--version", "lamas " LAMAS_VERSION);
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
  if (const std::optional<int> code = BeforeParse(app, std::vector<std::string>(argv + 1, argv + argc))) return *code;
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << lamas::ParseErrorLine(app, e) << "\n";
    return lamas::kUsageExitCode;
  } catch (const lamas::Interrupted& e) {
    return 128 + e.signal;
  } catch (const lamas::UsageError& e) {
    std::cerr << "lamas: " << lamas::FlagMessage(e) << "\n";
    return lamas::kUsageExitCode;
  } catch (const lamas::RuntimeFailure& e) {
    std::cerr << "lamas: " << e.what() << "\n";
    return lamas::kRuntimeFailureExitCode;
  } catch (const std::exception& e) {
    std::cerr << "lamas: internal error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
