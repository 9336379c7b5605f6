#include "common/core/markov_game.hpp"

#include "common/core/error.hpp"

namespace lamas {

Outcome MarkovGame::sample(StateId s, std::span<const int> joint, double u) const {
  std::vector<Outcome> all;
  outcomes(s, joint, all);
  LAMAS_CHECK(!all.empty(), "a non-terminal state has no outcome");
  double cumulative = 0.0;
  for (const Outcome& o : all) {
    cumulative += o.probability;
    if (u < cumulative) return o;
  }
  return all.back();  // u within rounding of 1
}

std::vector<StateId> MarkovGame::random_start_states() const { return NonTerminalStates(*this); }

std::vector<StateId> NonTerminalStates(const MarkovGame& game) {
  std::vector<StateId> states;
  for (StateId s = 0; s < game.num_states(); ++s) {
    if (!game.is_terminal(s)) states.push_back(s);
  }
  return states;
}

std::int64_t CountStateActionTuples(const MarkovGame& game) {
  std::int64_t total = 0;
  for (StateId s : NonTerminalStates(game)) {
    std::int64_t product = 1;
    for (int i = 0; i < game.num_agents(); ++i) product *= game.num_actions(s, i);
    total += product;
  }
  return total;
}

}  // namespace lamas
