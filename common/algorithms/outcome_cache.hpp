// File: outcome_cache.hpp
// Every outcome of every (non-terminal state, joint action) of a small game, read
// once from MarkovGame::outcomes, with MarkovGame::sample's draw replayed on them:
// for every u in [0, 1), outcome(entry(s, joint), u) equals game.sample(s, joint, u)
// (the interface requires every game's sample to equal the default, which is this
// draw). The engine's hot path then makes no virtual call per move, builds no
// Outcome, and draws the transition's uniform only where an entry has more than
// one outcome. Each outcome also keeps every agent's immediately normalised reward
// (NormalizeReward with the game's bounds: the same function, computed once).
//
// Games with more than kMaxEntries joint actions over their states are not cached
// (Build returns nullopt) and take the game's own sample.
//
//   std::optional<OutcomeCache> cache = OutcomeCache::Build(game);
//   const std::int32_t e = cache->entry(s, joint);
//   const int only = cache->only_outcome(e);
//   const int k = only >= 0 ? only : cache->pick(e, u);
//   const Outcome& o = cache->outcome(k);
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "common/core/markov_game.hpp"

namespace lamas {

class OutcomeCache {
 public:
  static constexpr std::int64_t kMaxEntries = std::int64_t{1} << 16;

  static std::optional<OutcomeCache> Build(const MarkovGame& game);

  // The entry of `joint` (one local action per agent) in non-terminal `s`:
  // first_entry(s) plus joint[i] * strides(s)[i] for every agent i (which a
  // caller drawing the actions one by one may add up as it goes).
  std::int32_t entry(StateId s, const int* joint) const {
    const std::int32_t* stride = strides(s);
    std::int32_t e = first_entry(s);
    for (int i = 0; i < num_agents_; ++i) e += joint[i] * stride[i];
    return e;
  }
  std::int32_t first_entry(StateId s) const { return first_entry_[s]; }
  const std::int32_t* strides(StateId s) const {
    return stride_.data() + static_cast<std::size_t>(s) * num_agents_;
  }
  // The entry's outcome index when it has only one (pick's for every u), else
  // -1: the outcome then depends on the transition's uniform. (Kept per entry:
  // one load on the hot path.)
  std::int32_t only_outcome(std::int32_t e) const { return only_[e]; }
  int num_outcomes() const { return static_cast<int>(outcomes_.size()); }
  // The outcome index sample(s, joint, u) returns: the first whose cumulative
  // probability exceeds u, else the last.
  int pick(std::int32_t e, double u) const {
    const int first = first_outcome_[e];
    const int last = first_outcome_[e + 1] - 1;
    double cumulative = 0.0;
    for (int k = first; k < last; ++k) {
      cumulative += outcomes_[k].probability;
      if (u < cumulative) return k;
    }
    return last;
  }
  const Outcome& outcome(int k) const { return outcomes_[k]; }
  // NormalizeReward(outcome(k).reward[agent], game.reward_bounds(agent)),
  // and all agents' at once (normalized_rewards(k)[agent]).
  double normalized_reward(int k, int agent) const { return normalized_rewards(k)[agent]; }
  const double* normalized_rewards(int k) const {
    return normalized_.data() + static_cast<std::size_t>(k) * num_agents_;
  }

 private:
  OutcomeCache() = default;

  int num_agents_ = 0;
  std::vector<std::int32_t> first_entry_;  // per state; -1 for terminal states
  std::vector<std::int32_t> stride_;       // per (state, agent): joint-index weight
  std::vector<std::int32_t> first_outcome_;  // per entry, and one past the last
  std::vector<std::int32_t> only_;           // per entry: its single outcome, or -1
  std::vector<Outcome> outcomes_;
  std::vector<double> normalized_;         // per (outcome, agent)
};

}  // namespace lamas
