#include "common/automata/reinforcement.hpp"

#include <cmath>

#include "common/automata/entropy.hpp"
#include "common/automata/portable_math.hpp"

namespace lamas {

double EntropyScaleOf(int num_actions, double K) {
  return Pow(MaxEntropyBits(num_actions), K);
}

void EntropyScale::recompute(double K) {
  K_ = K;
  for (int r = 0; r < kCachedActions; ++r) {
    cached_[r] = r <= 1 ? 0.0 : EntropyScaleOf(r, K);
    // d = 2^e exactly (frexp's mantissa 0.5) with 1/d a normal double: 1/d is exact.
    int exponent = 0;
    const bool power_of_two = cached_[r] > 0.0 && std::frexp(cached_[r], &exponent) == 0.5;
    const double inverse = power_of_two ? 1.0 / cached_[r] : 0.0;
    exact_inverse_[r] = power_of_two && std::isnormal(inverse) ? inverse : 0.0;
    divides_tiny_[r] = internal::TinyDivisor::Accepts(cached_[r]);
    tiny_[r] = divides_tiny_[r] ? internal::TinyDivisor(cached_[r]) : internal::TinyDivisor();
  }
}

double Reinforcement(const ReinforcementInput& in) {
  return internal::Beta(in, [&in](double x, int r) { return DividedExactly(x, EntropyScaleOf(r, in.K)); });
}

}  // namespace lamas
