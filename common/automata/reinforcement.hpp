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
//
// EntropyScale holds the denominators Hmax(r)^K for one K, each computed once
// with the same Pow call as Reinforcement makes (portable_math.hpp), so a signal computed
// with it is bit-identical to Reinforcement's, without a pow per signal. Where
// a denominator is a power of two (r = 2 for every K; r = 4 for integer K) it
// also keeps the reciprocal, exact then, and multiplies by it: x * (1/d) and
// x / d are the correctly rounded values of the same real number, so the same
// double, without a division.
//
// Example:
//   EntropyScale scale(/*K=*/1.0);
//   double beta = Reinforcement(in, scale);   // == Reinforcement(in) when in.K == 1
#pragma once

#include <array>

#include "common/automata/subnormal.hpp"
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
  double K = 1.0;                  // read by Reinforcement(in) only
};

// Hmax(r)^K = log2(r)^K, the denominator of Eq. (13): Pow(Log2(r), K), the same bits on every host.
double EntropyScaleOf(int num_actions, double K);

// EntropyScaleOf for one K, cached for r < kCachedActions (larger r call it).
class EntropyScale {
 public:
  static constexpr int kCachedActions = 16;

  explicit EntropyScale(double K = 1.0) { recompute(K); }
  double K() const { return K_; }
  // Recomputes the cache only when K changes (Experiment 9 grows it per episode).
  void set_K(double K) {
    if (K != K_) recompute(K);
  }
  double of(int num_actions) const {
    return num_actions < kCachedActions ? cached_[num_actions] : EntropyScaleOf(num_actions, K_);
  }
  // x / of(num_actions), by the exact reciprocal where there is one.
  double divide(double x, int num_actions) const {
    if (num_actions < kCachedActions) {
      if (exact_inverse_[num_actions] != 0.0) return TimesExactly(x, exact_inverse_[num_actions]);
      if (divides_tiny_[num_actions] && internal::IsTinyNonNegative(x))
        return tiny_[num_actions].divide(x);
    }
    return DividedExactly(x, of(num_actions));
  }

 private:
  void recompute(double K);

  double K_ = 1.0;
  std::array<double, kCachedActions> cached_{};
  std::array<double, kCachedActions> exact_inverse_{};  // 1 / cached_[r] when exact, else 0
  std::array<internal::TinyDivisor, kCachedActions> tiny_{};  // cached_[r], for subnormal x
  std::array<bool, kCachedActions> divides_tiny_{};           // TinyDivisor::Accepts(cached_[r])
};

namespace internal {
// Eq. (13) once, for both entry points; divide(x, r) returns x / Hmax(r)^K.
template <class Divide>
double Beta(const ReinforcementInput& in, Divide divide) {
  if (in.reached_own_goal) return 0.0;
  if (in.next_terminal || !in.use_entropy) return in.normalized_reward;
  if (in.next_num_actions <= 1) return 0.0;
  // A converged next state's entropy is subnormal: multiplied on the exact
  // integer path (subnormal.hpp), the same double as rn * H.
  const double beta = divide(TimesExactly(in.next_entropy, in.normalized_reward), in.next_num_actions);
  return beta < 0.0 ? 0.0 : (beta > 1.0 ? 1.0 : beta);
}
}  // namespace internal

// beta of Eq. (13) with K = in.K.
double Reinforcement(const ReinforcementInput& in);

// The same beta with K = scale.K() (in.K is not read).
inline double Reinforcement(const ReinforcementInput& in, const EntropyScale& scale) {
  return internal::Beta(in, [&scale](double x, int r) { return scale.divide(x, r); });
}

}  // namespace lamas
