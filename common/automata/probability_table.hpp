// File: probability_table.hpp
// Every automaton of a run (design S4): one S-model automaton per (non-terminal
// state, agent), its actions the agent's legal actions there, all starting
// uniform. Automata are numbered in order of state id, then agent id; that is the
// order of the table fingerprint (`table_sha256`) and of the wire shards.
//
// The table caches each automaton's entropy (bits) and their sum, kept exact at
// every write, because Eq. (13) reads the next state's entropy on every update.
//
// Example:
//   ProbabilityTable table(*game);
//   AutomatonId id = table.automaton(game->start_state(), /*agent=*/0);
//   std::span<const double> p = table.probabilities(id);
#pragma once

#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "common/automata/entropy.hpp"
#include "common/automata/s_model.hpp"
#include "common/core/markov_game.hpp"
#include "common/core/sha256.hpp"

namespace lamas {

using AutomatonId = std::int32_t;
inline constexpr AutomatonId kNoAutomaton = -1;

class ProbabilityTable {
 public:
  explicit ProbabilityTable(const MarkovGame& game);

  int num_agents() const { return num_agents_; }
  int num_automata() const { return static_cast<int>(offsets_.size()) - 1; }
  std::size_t num_probabilities() const { return values_.size(); }

  // kNoAutomaton for terminal states.
  AutomatonId automaton(StateId s, int agent) const {
    const std::int32_t slot = slot_of_state_[s];
    return slot < 0 ? kNoAutomaton : slot * num_agents_ + agent;
  }
  StateId state_of(AutomatonId id) const { return state_of_slot_[id / num_agents_]; }
  int agent_of(AutomatonId id) const { return id % num_agents_; }
  int num_actions(AutomatonId id) const { return offsets_[id + 1] - offsets_[id]; }

  std::span<const double> probabilities(AutomatonId id) const {
    return {values_.data() + offsets_[id], static_cast<std::size_t>(num_actions(id))};
  }
  double entropy(AutomatonId id) const {
    const double h = entropy_[id];
    return IsStale(h) ? refresh_entropy(id) : h;
  }
  double mean_entropy() const;
  // Computes every entropy that update_lazy or assign left stale, so that
  // entropy() then only reads: what threads reading one table at once need
  // (its probabilities unchanged meanwhile).
  void refresh_entropies() const {
    for (AutomatonId id = 0; id < num_automata(); ++id) {
      if (IsStale(entropy_[id])) refresh_entropy(id);
    }
  }

  // Applies one S-model update and refreshes the entropy cache (inline: the hot path).
  // An update that provably changed nothing (UpdateSModel's false) keeps the entropy.
  void update(AutomatonId id, int action, double beta, const LinearScheme& scheme) {
    if (UpdateSModel({values_.data() + offsets_[id], static_cast<std::size_t>(num_actions(id))},
                     action, beta, scheme)) {
      refresh_entropy(id);
    }
  }
  // The same update, its entropy computed when first read (entropy(),
  // mean_entropy()): the same double, since the entropy is a function of the
  // values alone, and no log2 for an automaton updated again before anyone
  // reads it. For a table read and written by one thread (the engine's run, the store).
  void update_lazy(AutomatonId id, int action, double beta, const LinearScheme& scheme) {
    if (UpdateSModel({values_.data() + offsets_[id], static_cast<std::size_t>(num_actions(id))},
                     action, beta, scheme)) {
      entropy_[id] = kStale;
    }
  }
  // Overwrites one automaton (checkpoints, wire shards); the values must be a
  // probability vector of the right size. Its entropy is computed when first
  // read: a replica overwritten by every shard reads only a few of them.
  void assign(AutomatonId id, std::span<const double> values);

  // All probabilities in automaton order, and their offsets (size num_automata+1).
  std::span<const double> values() const { return values_; }
  std::span<const std::int32_t> offsets() const { return offsets_; }

  // Every probability as an IEEE-754 little-endian double, in automaton order.
  void hash_into(Sha256& sha) const { sha.update_doubles(values_); }
  std::string sha256() const;

 private:
  // An entropy not yet recomputed is this NaN, which no entropy is: one load
  // tells both whether it is stale and its value.
  static constexpr double kStale = std::numeric_limits<double>::quiet_NaN();
  static bool IsStale(double h) { return h != h; }
  double refresh_entropy(AutomatonId id) const {
    return entropy_[id] = EntropyBits(probabilities(id));
  }

  int num_agents_;
  std::vector<std::int32_t> slot_of_state_;   // per state: index among non-terminal states or -1
  std::vector<StateId> state_of_slot_;
  std::vector<std::int32_t> offsets_;
  std::vector<double> values_;
  mutable std::vector<double> entropy_;  // kStale: not yet recomputed
};

}  // namespace lamas
