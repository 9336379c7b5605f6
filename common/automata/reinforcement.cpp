#include "common/automata/reinforcement.hpp"

#include <cmath>

#include "common/automata/entropy.hpp"

namespace lamas {

double EntropyScaleOf(int num_actions, double K) {
  return std::pow(MaxEntropyBits(num_actions), K);
}

void EntropyScale::recompute(double K) {
  K_ = K;
  for (int r = 0; r < kCachedActions; ++r) cached_[r] = r <= 1 ? 0.0 : EntropyScaleOf(r, K);
}

double Reinforcement(const ReinforcementInput& in) {
  return internal::Beta(in, [&in](int r) { return EntropyScaleOf(r, in.K); });
}

}  // namespace lamas
