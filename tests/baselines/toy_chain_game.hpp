// File: toy_chain_game.hpp
// A hand-checkable Markov game for the baselines' exact update tests, every agent
// with two actions (0, 1) in each non-terminal state:
//   state 0 --any joint--> state 1, agent i gets 1 + i + joint[i]
//   state 1 --all play 1--> state 2 (terminal), every agent reaches its goal and
//            gets 10 (i + 1)
//   state 1 --otherwise--> state 1, a collision, every agent gets -1
// Reward bounds [-1, 10 (i + 1)]. `agents` may be 1..kMaxAgents (3 for the
// two-player-only checks).
#pragma once

#include <string>
#include <vector>

#include "common/core/markov_game.hpp"

namespace lamas::testing {

class ToyChainGame : public MarkovGame {
 public:
  explicit ToyChainGame(int agents = 2) : agents_(agents) {}

  std::string name() const override { return "toy-chain"; }
  int num_agents() const override { return agents_; }
  int num_states() const override { return 3; }
  StateId start_state() const override { return 0; }
  bool is_terminal(StateId s) const override { return s == 2; }
  int num_actions(StateId s, int /*agent*/) const override { return s == 2 ? 0 : 2; }
  std::string action_name(StateId /*s*/, int /*agent*/, int action) const override {
    return action == 0 ? "zero" : "one";
  }
  std::string state_name(StateId s) const override {
    std::string name = std::to_string(s);  // not "s" + ...: g++ 12 -Wrestrict false positive
    return name.insert(0, 1, 's');
  }
  RewardBounds reward_bounds(int agent) const override { return {-1.0, 10.0 * (agent + 1)}; }

  void outcomes(StateId s, std::span<const int> joint, std::vector<Outcome>& out) const override {
    Outcome o;
    o.probability = 1.0;
    bool all_one = true;
    for (int i = 0; i < agents_; ++i) all_one = all_one && joint[i] == 1;
    if (s == 0) {
      o.next = 1;
      for (int i = 0; i < agents_; ++i) o.reward[i] = 1.0 + i + joint[i];
    } else if (all_one) {
      o.next = 2;
      o.goal_mask = (1u << agents_) - 1u;
      for (int i = 0; i < agents_; ++i) o.reward[i] = 10.0 * (i + 1);
    } else {
      o.next = 1;
      o.collision = true;
      for (int i = 0; i < agents_; ++i) o.reward[i] = -1.0;
    }
    out.assign(1, o);
  }

 private:
  int agents_;
};

}  // namespace lamas::testing
