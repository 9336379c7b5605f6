// File: reinforcement.hpp
// The reinforcement signal beta of the seed paper's Eq. (13), as fixed by design
// S2 and S3. After a transition s -> s' for agent i:
//   beta = 0                                   if i reached its own goal in s'
//   beta = rn                                  if s' is terminal (another agent ended it)
//   beta = rn * H_i(s') / Hmax_i(s')^K         otherwise (clamped to [0, 1];
//                                              0 when s' has a single action)
// Without entropy (the basic algorithm and Algorithm 1): 0 on the goal, else rn.
// rn is the agent's reward normalised so that the best reward maps to 0:
//   rn = (r_max - r) / (r_max - r_min).
#pragma once

#include "common/core/markov_game.hpp"

namespace lamas {

inline double NormalizeReward(double reward, const RewardBounds& bounds) {
  const double rn = (bounds.max - reward) / (bounds.max - bounds.min);
  return rn < 0.0 ? 0.0 : (rn > 1.0 ? 1.0 : rn);
}

struct ReinforcementInput {
  bool reached_own_goal = false;
  bool next_terminal = false;
  double normalized_reward = 0.0;  // rn in [0, 1]
  bool use_entropy = true;
  double next_entropy = 0.0;       // H_i(s') in bits
  int next_num_actions = 1;        // r(s') of agent i's automaton in s'
  double K = 1.0;
};

double Reinforcement(const ReinforcementInput& in);

}  // namespace lamas
