// File: q_common.hpp
// What the Q-learning baselines share (Hu & Wellman 2003 section 5.1.3; Watkins):
// * QTable: Q-values in one block per state, over either the agent's own actions
//   (single-agent Q) or the joint actions (Nash-Q, Nash bargaining), in one or more
//   layers (one per modelled agent), with a visit count per (state, entry).
//   Joint entries are numbered in ForEachJointAction order (agent 0 slowest).
// * Explorer: the acting rule. Offline protocol (config.explore_uniform): uniform
//   random actions. Online: epsilon-greedy with epsilon = config.epsilon, or
//   1 / (1 + n(s)) (n(s) = this agent's earlier visits to s) when epsilon < 0.
//   Draws: Stream::kBaseline for the explore-or-not coin, Stream::kExploration for
//   the uniform action, both keyed (global step, state, agent).
// * LearningRate: config.alpha, or 1 / n(s, a) when config.alpha <= 0.
//
// Example:
//   QTable q(*game, /*joint=*/true, /*layers=*/2);
//   const int k = JointIndex(*game, s, joint);
//   q.at(0, s, k) += LearningRate(config, q.bump_count(s, k)) * (target - q.at(0, s, k));
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "common/algorithms/learner.hpp"
#include "common/core/counter_rng.hpp"
#include "common/core/markov_game.hpp"
#include "common/core/sha256.hpp"

namespace lamas {

// Throws UsageError naming the flag when alpha, gamma, epsilon or max_steps is out of range.
void ValidateQConfig(const RunConfig& config);

double LearningRate(const RunConfig& config, int visits);

// Index of the largest value, ties (within `tolerance`) to the lowest index.
int ArgmaxLowest(std::span<const double> values, double tolerance = 0.0);

// Entry of `joint` in s's joint-action block, and agent's action in entry `index`.
int JointIndex(const MarkovGame& game, StateId s, std::span<const int> joint);
int ActionInJoint(const MarkovGame& game, StateId s, int index, int agent);

class QTable {
 public:
  // joint: entries are joint actions; otherwise agent `owner`'s own actions.
  QTable(const MarkovGame& game, bool joint, int layers, int owner = 0);

  int width(StateId s) const { return offsets_[s + 1] - offsets_[s]; }
  std::span<const double> row(int layer, StateId s) const {
    return {values_[layer].data() + offsets_[s], static_cast<std::size_t>(width(s))};
  }
  double at(int layer, StateId s, int entry) const { return values_[layer][offsets_[s] + entry]; }
  double& at(int layer, StateId s, int entry) { return values_[layer][offsets_[s] + entry]; }
  // Counts one more visit of (s, entry) and returns the new count.
  int bump_count(StateId s, int entry) { return ++counts_[offsets_[s] + entry]; }

  // Layer by layer, state ids ascending, entries in order; IEEE-754 LE doubles.
  void hash_into(Sha256& sha) const;

 private:
  std::vector<int> offsets_;  // per state, size num_states + 1
  std::vector<std::vector<double>> values_;
  std::vector<int> counts_;
};

class Explorer {
 public:
  Explorer(const MarkovGame& game, const RunConfig& config, std::uint64_t seed, int run, int agent);

  // The action to play in s; `greedy()` is called only when the agent exploits.
  template <typename Greedy>
  int choose(StateId s, std::uint64_t step, Greedy&& greedy) {
    if (!uniform_) {
      const double epsilon = epsilon_ < 0.0 ? 1.0 / (1.0 + visits_[s]) : epsilon_;
      ++visits_[s];
      if (rng_.uniform(step, Stream::kBaseline, s, agent_) >= epsilon) return greedy();
    }
    const auto n = static_cast<std::uint64_t>(game_->num_actions(s, agent_));
    return static_cast<int>(rng_.below(n, step, Stream::kExploration, s, agent_));
  }

 private:
  const MarkovGame* game_;
  bool uniform_;
  double epsilon_;
  CounterRng rng_;
  int agent_;
  std::vector<int> visits_;  // per state
};

}  // namespace lamas
