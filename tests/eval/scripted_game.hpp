// File: scripted_game.hpp
// A tiny MarkovGame written out by hand for the evaluation tests: every state's
// action counts and every (state, joint action) outcome list are given explicitly.
//
// Example:
//   ScriptedGame game(/*num_agents=*/1, /*num_states=*/2);  // state 1 stays terminal
//   game.set_actions(0, {2});
//   game.set_outcomes(0, {0}, {Step(1, {5.0})});     // action 0: +5, then the end
//   game.set_outcomes(0, {1}, {Step(0, {1.0})});     // action 1: +1, play again
#pragma once

#include <map>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "common/core/markov_game.hpp"

namespace lamas::testing {

// One outcome of a joint action; `reward` lists one value per agent.
inline Outcome Step(StateId next, std::vector<double> reward, double probability = 1.0) {
  Outcome o;
  o.next = next;
  o.probability = probability;
  for (size_t i = 0; i < reward.size(); ++i) o.reward[i] = reward[i];
  return o;
}

class ScriptedGame : public MarkovGame {
 public:
  // All states start terminal (no actions) until set_actions gives them some.
  ScriptedGame(int num_agents, int num_states)
      : num_agents_(num_agents), actions_(static_cast<size_t>(num_states)) {}

  void set_actions(StateId s, std::vector<int> counts) { actions_[s] = std::move(counts); }
  void set_outcomes(StateId s, std::vector<int> joint, std::vector<Outcome> outcomes) {
    outcomes_[{s, std::move(joint)}] = std::move(outcomes);
  }
  // The same outcomes for every joint action of s.
  void set_all_outcomes(StateId s, const std::vector<Outcome>& outcomes) {
    ForEachJointAction(*this, s, [&](std::span<const int> joint) {
      set_outcomes(s, {joint.begin(), joint.end()}, outcomes);
    });
  }

  std::string name() const override { return "scripted"; }
  int num_agents() const override { return num_agents_; }
  int num_states() const override { return static_cast<int>(actions_.size()); }
  StateId start_state() const override { return 0; }
  bool is_terminal(StateId s) const override { return actions_[s].empty(); }
  int num_actions(StateId s, int agent) const override {
    return actions_[s].empty() ? 0 : actions_[s][agent];
  }
  std::string action_name(StateId, int, int action) const override {
    return std::to_string(action).insert(0, 1, 'a');
  }
  std::string state_name(StateId s) const override { return std::to_string(s).insert(0, 1, 's'); }
  RewardBounds reward_bounds(int) const override { return {-10.0, 10.0}; }
  void outcomes(StateId s, std::span<const int> joint, std::vector<Outcome>& out) const override {
    const auto it = outcomes_.find({s, std::vector<int>(joint.begin(), joint.end())});
    if (it == outcomes_.end()) {
      throw std::logic_error("scripted game: no outcome for state " + state_name(s));
    }
    out = it->second;
  }

 private:
  int num_agents_;
  std::vector<std::vector<int>> actions_;
  std::map<std::pair<StateId, std::vector<int>>, std::vector<Outcome>> outcomes_;
};

}  // namespace lamas::testing
