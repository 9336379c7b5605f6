#include "common/experiments/reproduce/lock_in.hpp"

#include <algorithm>

#include "common/algorithms/la_learner.hpp"
#include "common/baselines/abtahi_learner.hpp"
#include "common/eval/nash_path.hpp"
#include "common/games/grid_game.hpp"

namespace lamas {
namespace {

// The rollout's states, from the start, until it ends or leaves the step budget.
std::vector<StateId> RolloutStates(const GridGame& game, const JointPolicy& policy) {
  const std::vector<std::vector<int>> paths = PolicyPaths(game, policy);
  std::vector<StateId> states;
  std::vector<int> cells(paths.size());
  for (std::size_t t = 0; t < paths[0].size(); ++t) {
    for (std::size_t i = 0; i < paths.size(); ++i) cells[i] = paths[i][t];
    states.push_back(game.state_of(cells));
  }
  return states;
}

bool CycleIsCertain(const MarkovGame& game, const JointPolicy& policy,
                    const ProbabilityTable& table, const std::vector<StateId>& cycle) {
  for (StateId s : cycle) {
    for (int agent = 0; agent < game.num_agents(); ++agent) {
      const AutomatonId id = table.automaton(s, agent);
      if (id == kNoAutomaton) return false;
      if (table.probabilities(id)[policy.action(s, agent)] <= kLockInCertainty) return false;
    }
  }
  return true;
}

}  // namespace

const ProbabilityTable* AutomataOf(const Learner& learner) {
  if (const auto* la = dynamic_cast<const LaLearner*>(&learner)) return &la->table();
  if (const auto* abtahi = dynamic_cast<const AbtahiLearner*>(&learner)) return &abtahi->table();
  return nullptr;
}

LockIn DetectLockIn(const MarkovGame& game, const JointPolicy& policy,
                    const ProbabilityTable* table) {
  LockIn result;
  const auto* grid = dynamic_cast<const GridGame*>(&game);
  if (grid == nullptr) return result;
  const std::vector<StateId> states = RolloutStates(*grid, policy);
  for (std::size_t t = 1; t < states.size(); ++t) {
    if (game.is_terminal(states[t])) break;
    const auto first = std::find(states.begin(), states.begin() + t, states[t]);
    if (first == states.begin() + t) continue;
    result.cycles = true;
    result.cycle.assign(first, states.begin() + t);
    result.locked = table != nullptr && CycleIsCertain(game, policy, *table, result.cycle);
    break;
  }
  return result;
}

}  // namespace lamas
