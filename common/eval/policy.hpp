// File: policy.hpp
// A deterministic joint policy: one local action per (state, agent), kNoAction in
// terminal states. Learned greedy policies (design S10: argmax, ties to the lowest
// index) and baselines' policies are judged in this form.
#pragma once

#include <string>
#include <vector>

#include "common/core/markov_game.hpp"

namespace lamas {

inline constexpr int kNoAction = -1;

class JointPolicy {
 public:
  JointPolicy() = default;
  JointPolicy(int num_states, int num_agents)
      : num_agents_(num_agents), actions_(static_cast<size_t>(num_states) * num_agents, kNoAction) {}

  int num_agents() const { return num_agents_; }
  int num_states() const { return num_agents_ == 0 ? 0 : static_cast<int>(actions_.size()) / num_agents_; }
  int action(StateId s, int agent) const { return actions_[static_cast<size_t>(s) * num_agents_ + agent]; }
  void set_action(StateId s, int agent, int a) { actions_[static_cast<size_t>(s) * num_agents_ + agent] = a; }
  std::span<const int> joint(StateId s) const {
    return {actions_.data() + static_cast<size_t>(s) * num_agents_, static_cast<size_t>(num_agents_)};
  }
  bool operator==(const JointPolicy&) const = default;

 private:
  int num_agents_ = 0;
  std::vector<int> actions_;
};

}  // namespace lamas
