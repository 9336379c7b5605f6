#include "common/automata/probability_table.hpp"

#include <cmath>

#include "common/automata/entropy.hpp"
#include "common/core/error.hpp"

namespace lamas {

ProbabilityTable::ProbabilityTable(const MarkovGame& game)
    : num_agents_(game.num_agents()), slot_of_state_(game.num_states(), -1) {
  LAMAS_CHECK(num_agents_ >= 1 && num_agents_ <= kMaxAgents, "agent count");
  for (StateId s = 0; s < game.num_states(); ++s) {
    if (game.is_terminal(s)) continue;
    slot_of_state_[s] = static_cast<std::int32_t>(state_of_slot_.size());
    state_of_slot_.push_back(s);
  }
  offsets_.reserve(state_of_slot_.size() * num_agents_ + 1);
  offsets_.push_back(0);
  for (StateId s : state_of_slot_) {
    for (int i = 0; i < num_agents_; ++i) {
      const int r = game.num_actions(s, i);
      LAMAS_CHECK(r >= 1, "a non-terminal state needs at least one action per agent");
      for (int k = 0; k < r; ++k) values_.push_back(1.0 / r);
      offsets_.push_back(static_cast<std::int32_t>(values_.size()));
    }
  }
  entropy_.resize(num_automata());
  for (AutomatonId id = 0; id < num_automata(); ++id) {
    entropy_[id] = MaxEntropyBits(num_actions(id));
  }
}

// Summed afresh in automaton order, so the mean is a function of the values
// alone: a replica filled shard by shard (the networked referee) and the
// engine's table updated step by step agree to the last bit, which a running
// sum updated in each one's own order did not.
double ProbabilityTable::mean_entropy() const {
  double sum = 0.0;
  for (AutomatonId id = 0; id < num_automata(); ++id) sum += entropy(id);
  return num_automata() == 0 ? 0.0 : sum / num_automata();
}

void ProbabilityTable::assign(AutomatonId id, std::span<const double> values) {
  LAMAS_CHECK(static_cast<int>(values.size()) == num_actions(id), "automaton size");
  double sum = 0.0;
  for (double v : values) {
    LAMAS_CHECK(std::isfinite(v) && v >= 0.0 && v <= 1.0, "probability outside [0, 1]");
    sum += v;
  }
  LAMAS_CHECK(std::abs(sum - 1.0) <= 1e-9, "probabilities must sum to 1");
  std::copy(values.begin(), values.end(), values_.begin() + offsets_[id]);
  entropy_[id] = kStale;
}

std::string ProbabilityTable::sha256() const {
  Sha256 sha;
  hash_into(sha);
  return sha.hex_digest();
}

}  // namespace lamas
