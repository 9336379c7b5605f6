#include "common/experiments/policy_io.hpp"

#include <sstream>
#include <vector>

#include "common/core/error.hpp"
#include "common/games/game_file.hpp"

namespace lamas {
namespace {

std::vector<std::string> SplitTabs(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream stream(line);
  std::string field;
  while (std::getline(stream, field, '\t')) fields.push_back(field);
  return fields;
}

int ActionByName(const MarkovGame& game, StateId s, int agent, const std::string& name) {
  for (int k = 0; k < game.num_actions(s, agent); ++k) {
    if (game.action_name(s, agent, k) == name) return k;
  }
  return kNoAction;
}

}  // namespace

std::string PolicyToTsv(const MarkovGame& game, const JointPolicy& policy) {
  std::ostringstream out;
  out << "# lamas policy\tgame=" << game.name() << "\thash=" << GameHash(game) << "\n";
  for (StateId s : NonTerminalStates(game)) {
    out << s << '\t' << game.state_name(s);
    for (int i = 0; i < game.num_agents(); ++i) {
      out << '\t' << game.action_name(s, i, policy.action(s, i));
    }
    out << '\n';
  }
  return out.str();
}

JointPolicy PolicyFromTsv(const MarkovGame& game, const std::string& text, const std::string& source) {
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line) || line.rfind("# lamas policy", 0) != 0) {
    throw UsageError(source + ":1: not a lamas policy file (expected a '# lamas policy' header)");
  }
  const std::string hash = GameHash(game);
  if (line.find("hash=" + hash) == std::string::npos) {
    throw UsageError(source + ":1: the policy was learned on another game (its hash differs from " +
                     game.name() + "'s)");
  }
  JointPolicy policy(game.num_states(), game.num_agents());
  int line_number = 1;
  int rows = 0;
  while (std::getline(in, line)) {
    ++line_number;
    if (line.empty()) continue;
    const std::vector<std::string> f = SplitTabs(line);
    const std::string where = source + ":" + std::to_string(line_number) + ": ";
    if (static_cast<int>(f.size()) != 2 + game.num_agents()) {
      throw UsageError(where + "expected " + std::to_string(2 + game.num_agents()) + " tab-separated fields");
    }
    StateId s = kNoState;
    try {
      s = static_cast<StateId>(std::stoi(f[0]));
    } catch (const std::exception&) {
      throw UsageError(where + "state id '" + f[0] + "' is not a number");
    }
    if (s < 0 || s >= game.num_states() || game.is_terminal(s)) {
      throw UsageError(where + "state " + f[0] + " is not a non-terminal state of " + game.name());
    }
    for (int i = 0; i < game.num_agents(); ++i) {
      const int a = ActionByName(game, s, i, f[2 + i]);
      if (a == kNoAction) {
        throw UsageError(where + "'" + f[2 + i] + "' is not a legal action of agent " +
                         std::to_string(i + 1) + " in state " + game.state_name(s));
      }
      policy.set_action(s, i, a);
    }
    ++rows;
  }
  if (rows != static_cast<int>(NonTerminalStates(game).size())) {
    throw UsageError(source + ": the policy covers " + std::to_string(rows) + " states, the game has " +
                     std::to_string(NonTerminalStates(game).size()));
  }
  return policy;
}

std::string PolicyBoards(const MarkovGame& game, const JointPolicy& policy, std::size_t max_boards) {
  std::ostringstream out;
  out << game.render_legend();
  if (!game.render_legend().empty()) out << "\n";
  const std::vector<StateId> states = NonTerminalStates(game);
  std::size_t shown = 0;
  for (StateId s : states) {
    if (shown++ == max_boards) {
      out << "... and " << states.size() - max_boards << " more states: policy.tsv has every state's actions "
          << "(lamas train --full writes every board here)\n";
      break;
    }
    out << "state " << game.state_name(s) << ":";
    for (int i = 0; i < game.num_agents(); ++i) {
      out << "  agent " << i + 1 << " " << game.action_name(s, i, policy.action(s, i));
    }
    out << "\n" << game.render(s) << "\n";
  }
  return out.str();
}

}  // namespace lamas
