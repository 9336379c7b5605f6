// `lamas games` and `lamas describe`: what games there are and what one looks like.
#include <iomanip>
#include <iostream>
#include <memory>

#include "common/algorithms/dummy_agents.hpp"
#include "common/games/game_file.hpp"
#include "common/games/registry.hpp"
#include "services/lamas/commands.hpp"

namespace lamas {
namespace {

void ListGames() {
  std::cout << std::left << std::setw(14) << "game" << std::setw(8) << "agents" << std::setw(8)
            << "states" << std::setw(14) << "non-terminal" << std::setw(8) << "tuples" << "summary\n";
  for (const GameEntry& entry : BuiltinGames().entries()) {
    const GamePtr game = entry.make();
    std::cout << std::setw(14) << entry.name << std::setw(8) << game->num_agents() << std::setw(8)
              << game->num_states() << std::setw(14) << NonTerminalStates(*game).size() << std::setw(8)
              << CountStateActionTuples(*game) << entry.summary << "\n";
  }
  std::cout << "\nstates: every state of the game; non-terminal: those where the agents act (an automaton per\n"
               "agent each); tuples: (non-terminal state, joint action) pairs.\n"
               "Also: --game FILE.textproto (a general Markov game) or --game FILE.grid (a grid layout).\n";
}

void Describe(const std::string& spec) {
  const GamePtr game = LoadGame(spec);
  const std::vector<StateId> states = NonTerminalStates(*game);
  std::cout << "game " << game->name() << "\n"
            << "agents " << game->num_agents() << "\n"
            << "states " << game->num_states() << ", non-terminal " << states.size() << "\n"
            << "state-action tuples " << CountStateActionTuples(*game) << "\n"
            << "automata " << states.size() * game->num_agents() << "\n"
            << "max dummy agents " << MaxDummyStates(*game) * game->num_agents() << "\n"
            << "start " << game->state_name(game->start_state()) << "\n";
  for (int i = 0; i < game->num_agents(); ++i) {
    std::cout << "agent " << i + 1 << " rewards in [" << game->reward_bounds(i).min << ", "
              << game->reward_bounds(i).max << "]\n";
  }
  std::cout << "hash " << GameHash(*game) << "\n\nstart:\n" << game->render(game->start_state())
            << game->render_legend() << "\n";
}

}  // namespace

void AddGamesCommands(CLI::App& app) {
  app.add_subcommand("games", "list the built-in games with their sizes")->callback(ListGames);
  auto game = std::make_shared<std::string>("gg1");
  CLI::App* describe = app.add_subcommand("describe", "print a game's counts and its board");
  describe->add_option("--game", *game, "built-in game, .textproto or .grid file")->capture_default_str();
  describe->callback([game] { Describe(*game); });
}

}  // namespace lamas
