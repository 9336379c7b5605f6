#include "common/algorithms/dummy_agents.hpp"

#include <algorithm>
#include <string>

#include "common/core/error.hpp"

namespace lamas {

int MaxDummyStates(const MarkovGame& game) {
  const int m = static_cast<int>(NonTerminalStates(game).size());
  return m > 0 ? m - 1 : 0;
}

int ResolveDummyStates(const MarkovGame& game, int requested) {
  const int max = MaxDummyStates(game);
  if (requested == -1) return max;
  if (requested < 0 || requested > max) {
    throw ParameterError("dummy_states", "must be between 0 and " + std::to_string(max) +
                                             " (m - 1) for this game, or 'max'; got " + std::to_string(requested));
  }
  return requested;
}

DummyAgents::DummyAgents(const MarkovGame& game, int num_groups, DummyMode mode,
                         const CounterRng& rng)
    : rng_(rng), non_terminal_(NonTerminalStates(game)), occupied_(game.num_states(), 0),
      mode_(mode) {
  LAMAS_CHECK(num_groups >= 0 && num_groups <= static_cast<int>(non_terminal_.size()),
              "dummy group count");
  // A partial Fisher-Yates shuffle: the first num_groups states of a random permutation.
  std::vector<StateId> pool = non_terminal_;
  for (int g = 0; g < num_groups; ++g) {
    const auto pick = g + rng_.below(pool.size() - g, 0, Stream::kDummyPlacement, g, 0);
    std::swap(pool[g], pool[pick]);
    position_.push_back(pool[g]);
  }
  for (int g = 0; g < num_groups; ++g) by_state_.push_back(g);
  std::sort(by_state_.begin(), by_state_.end(), [this](int x, int y) { return position_[x] < position_[y]; });
}

void DummyAgents::acting_groups(StateId real_state, std::vector<int>& out) {
  out.clear();
  blocked_.clear();
  if (mode_ == DummyMode::kAnchored) {
    // Anchored groups stand on distinct states in by_state_'s order: all of
    // them but the one on the real agents' state (if any), copied in two spans.
    auto at = std::lower_bound(by_state_.begin(), by_state_.end(), real_state,
                               [this](int g, StateId s) { return position_[g] < s; });
    out.assign(by_state_.begin(), at);
    if (at != by_state_.end() && position_[*at] == real_state) ++at;
    out.insert(out.end(), at, by_state_.end());
    return;
  }
  for (int g = 0; g < num_groups(); ++g) {
    const StateId s = position_[g];
    if (s == real_state) continue;
    if (occupied_[s]) {
      blocked_.push_back(g);
      continue;
    }
    occupied_[s] = 1;
    out.push_back(g);
  }
  for (int g : out) occupied_[position_[g]] = 0;
}

StateId DummyAgents::random_state(std::uint64_t step, int group) const {
  return non_terminal_[rng_.below(non_terminal_.size(), step, Stream::kWalkerRestart, group + 1, 0)];
}

void DummyAgents::advance(int group, StateId next, bool next_terminal, std::uint64_t step) {
  if (mode_ == DummyMode::kAnchored) return;
  position_[group] = next_terminal ? random_state(step, group) : next;
}

void DummyAgents::restart_blocked(std::uint64_t step) {
  for (int g : blocked_) position_[g] = random_state(step, g);
}

}  // namespace lamas
