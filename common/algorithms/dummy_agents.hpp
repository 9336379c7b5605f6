// File: dummy_agents.hpp
// The stigmergic dummy agents (seed paper Fig. 3 lines 24-40; design S6). N dummy
// states, 0 <= N <= m - 1 for m non-terminal states, are drawn without replacement
// at run start; each holds a group of one dummy per real agent, so at most
// (m - 1) n dummy agents. Group g is actor g + 1 of la_step.hpp.
// * anchored (default, Fig. 3 as written): groups stay on their states.
// * walking: a group moves to the state its joint action led to, and restarts on a
//   random non-terminal state after reaching a terminal one.
// A group on the real agents' OldState skips the step. In walking mode two groups
// can meet; the lower-numbered one acts and the others skip, so that every
// automaton is updated at most once per step (S5); a group that skipped because it
// met another restarts on a random state.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "common/algorithms/learner.hpp"
#include "common/core/counter_rng.hpp"
#include "common/core/markov_game.hpp"

namespace lamas {

// The dummy-state count that `--dummies max` means: m - 1.
int MaxDummyStates(const MarkovGame& game);

// Resolves RunConfig::dummy_states (-1 = max); throws UsageError when out of range.
int ResolveDummyStates(const MarkovGame& game, int requested);

class DummyAgents {
 public:
  DummyAgents(const MarkovGame& game, int num_groups, DummyMode mode, const CounterRng& rng);

  int num_groups() const { return static_cast<int>(position_.size()); }
  DummyMode mode() const { return mode_; }
  std::span<const StateId> positions() const { return position_; }

  // Which groups act in `step` given the real agents' state (S5, S6). Anchored
  // groups come in the order of their states, which is the table's order (on
  // a large grid the step then walks the table instead of jumping about it);
  // the order changes no result, as every automaton has at most one update a step.
  void acting_groups(StateId real_state, std::vector<int>& out);
  // After group g's move to `next` (walking mode only; anchored groups stay).
  void advance(int group, StateId next, bool next_terminal, std::uint64_t step);
  // Walking mode: groups that skipped because they met another group restart.
  void restart_blocked(std::uint64_t step);

 private:
  StateId random_state(std::uint64_t step, int group) const;

  const CounterRng& rng_;
  std::vector<StateId> non_terminal_;
  std::vector<StateId> position_;
  std::vector<int> by_state_;  // the groups in the order of their (start) states
  std::vector<int> blocked_;
  std::vector<std::uint8_t> occupied_;  // per state, scratch for acting_groups
  DummyMode mode_;
};

}  // namespace lamas
