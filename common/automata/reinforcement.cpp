#include "common/automata/reinforcement.hpp"

#include <cmath>

#include "common/automata/entropy.hpp"

namespace lamas {

double Reinforcement(const ReinforcementInput& in) {
  if (in.reached_own_goal) return 0.0;
  if (in.next_terminal || !in.use_entropy) return in.normalized_reward;
  if (in.next_num_actions <= 1) return 0.0;
  const double scale = std::pow(MaxEntropyBits(in.next_num_actions), in.K);
  const double beta = in.normalized_reward * in.next_entropy / scale;
  return beta < 0.0 ? 0.0 : (beta > 1.0 ? 1.0 : beta);
}

}  // namespace lamas
