// File: s_model.hpp
// The S-model linear update of a variable-structure learning automaton (seed
// paper Eq. 7; design S1). beta in [0, 1] is the environment's response: 0 is
// favourable, 1 unfavourable. For the chosen action i of r actions:
//   p_i += a(1 - beta)(1 - p_i) - b beta p_i
//   p_j += -a(1 - beta) p_j + b beta (1/(r - 1) - p_j)      for j != i
// Schemes: L_R-I (b = 0), L_R-P (b = a), L_R-eP (b = eps a).
// Contract: after every update the vector is finite, in [0, 1] and sums to 1
// (it is renormalised to stop rounding drift).
//
// Example:
//   LinearScheme lri = LinearScheme::RewardInaction(/*a=*/0.05);
//   UpdateSModel(probabilities, /*chosen=*/2, /*beta=*/0.3, lri);
#pragma once

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <span>
#include <string>

#include "common/automata/subnormal.hpp"
#include "common/core/error.hpp"

namespace lamas {

struct LinearScheme {
  double a = 0.05;  // reward parameter, (0, 1]
  double b = 0.0;   // penalty parameter, [0, 1]

  static LinearScheme RewardInaction(double a) { return {a, 0.0}; }
  static LinearScheme RewardPenalty(double a) { return {a, a}; }
  static LinearScheme RewardEpsilonPenalty(double a, double epsilon) { return {a, epsilon * a}; }

  // "L_R-I", "L_R-P", "L_R-eP" or "linear(a, b)".
  std::string name() const;
};

// Throws UsageError naming the parameter when a or b is out of range.
void ValidateScheme(const LinearScheme& scheme);

namespace internal {
// Eq. (7) for one probability q of r (q in [0, 1]), clamped to [0, 1].
// L_R-I (b = 0): the penalty terms are +0, and x - (+0), x + (+0) and the
// expressions without them round to the same double for every q in [0, 1]
// (a -0 only ever meets a q that absorbs it), so the first form is the general
// one to the last bit, without its division.
// A subnormal q is multiplied exactly on the integer path (subnormal.hpp):
// the same double as reward * q, without the FPU's slow path.
inline double RewardInactionStep(double q, bool chosen, double reward) {
  q += chosen ? reward * (1.0 - q) : -TimesExactly(q, reward);
  return q < 0.0 ? 0.0 : (q > 1.0 ? 1.0 : q);
}
inline double LinearStep(double q, bool chosen, double reward, double penalty, double spread) {
  if (chosen) {
    q += reward * (1.0 - q) - TimesExactly(q, penalty);
  } else {
    q += -TimesExactly(q, reward) + spread - TimesExactly(q, penalty);
  }
  return q < 0.0 ? 0.0 : (q > 1.0 ? 1.0 : q);
}

// Whether the L_R-I steps below leave p[0..size) exactly as it is: the fixed
// point where a converged automaton spends most of a long run (40% of the
// updates of `lamas train` on GG1 with a dummy on every state). It holds when
// the chosen action is certain (1 + w(1 - 1) = 1) and every other value is
// +0 or a subnormal m 2^-1074 with m w < 1/2, so that TimesExactly(q, w)
// rounds to +0 and q - 0 = q; their sum, below 2^-1021, is far under half an
// ulp of 1, so the vector still sums to exactly 1 and is not renormalised.
// m < 2^52 converts exactly and fl(m w) <= m w (1 + 2^-53), so fl(m w) <
// 0.49 proves m w < 1/2: the test may miss a fixed point near the bound (the
// full update then computes the same values), never claims a false one.
inline bool RewardInactionKeeps(const double* p, int size, int chosen, double reward) {
  if (p[chosen] != 1.0) return false;
  for (int j = 0; j < size; ++j) {
    if (j == chosen) continue;
    const std::uint64_t m = std::bit_cast<std::uint64_t>(p[j]);
    if (m >= kMinNormalBits || static_cast<double>(m) * reward >= 0.49) return false;
  }
  return true;
}

// RewardInactionKeeps for one reward w fixed in advance (an engine's run: the
// largest reward, a), the same answer in fewer instructions: the largest bit
// pattern of the other values must be below bound(), the least m with
// fl(m w) >= 0.49 (at most the first normal's bits, so a -0, whose sign bit
// is set, fails, as it does there).
class RewardInactionFixedPoint {
 public:
  explicit RewardInactionFixedPoint(double reward);
  std::uint64_t bound() const { return bound_; }
  bool keeps(const double* p, int size, int chosen) const {
    if (p[chosen] != 1.0) return false;
    std::uint64_t most = 0;
    for (int j = 0; j < size; ++j) {
      const std::uint64_t m = j == chosen ? 0 : std::bit_cast<std::uint64_t>(p[j]);
      most = m > most ? m : most;
    }
    return most < bound_;
  }

 private:
  std::uint64_t bound_ = 0;
};

// Eq. (7) on p[0..r): the steps above in action order, summed in that order,
// then the renormalisation. With kFixed > 0 (r == kFixed) the vector is
// worked on in registers and stored once: the same operations in the same
// order, so the same doubles, without a store-to-load round trip per value.
// Returns false when it has proved that no value changes (the fixed point
// above, whose arithmetic is then skipped), true otherwise. Out of line, so
// that the dispatching UpdateSModel below inlines into its caller and each
// kernel keeps a frame of its own size (19 instructions less per update).
template <int kFixed>
[[gnu::noinline]] inline bool UpdateSModelOn(double* p, int r, int chosen, double beta,
                                             const LinearScheme& scheme) {
  constexpr int kSlots = kFixed > 0 ? kFixed : 1;
  double local[kSlots];
  double* q = kFixed > 0 ? local : p;
  const int size = kFixed > 0 ? kFixed : r;
  const double reward = scheme.a * (1.0 - beta);
  double sum = 0.0;
  if (scheme.b == 0.0) {
    if (RewardInactionKeeps(p, size, chosen, reward)) return false;
#pragma GCC unroll 8
    for (int j = 0; j < size; ++j) {
      q[j] = RewardInactionStep(p[j], j == chosen, reward);
      sum += q[j];
    }
  } else {
    const double penalty = scheme.b * beta;
    const double spread = penalty / (size - 1);
#pragma GCC unroll 8
    for (int j = 0; j < size; ++j) {
      q[j] = LinearStep(p[j], j == chosen, reward, penalty, spread);
      sum += q[j];
    }
  }
  // sum > 0 and finite (a NaN fails both compares).
  LAMAS_CHECK(sum > 0.0 && sum < std::numeric_limits<double>::infinity(),
              "probability vector degenerated");
  // sum == 1 (a converged vector, almost always): q * (1 / 1) == q for every
  // double, so the values are stored as they are, without the division.
  if (sum == 1.0) {
    if constexpr (kFixed > 0) {
      for (int j = 0; j < size; ++j) p[j] = q[j];
    }
    return true;
  }
  const double inverse = 1.0 / sum;
#pragma GCC unroll 8
  for (int j = 0; j < size; ++j) p[j] = TimesExactly(q[j], inverse);
  return true;
}
}  // namespace internal

// Inline: the engine's innermost loop (every LA update of every run). Two to
// four actions (the grid games' automata) take the copies that work in registers.
// Returns false only when no value changed (RewardInactionKeeps): the caller
// may then keep the automaton's cached entropy. True may also mean no change.
inline bool UpdateSModel(std::span<double> p, int chosen, double beta, const LinearScheme& scheme) {
  const int r = static_cast<int>(p.size());
  LAMAS_CHECK(static_cast<unsigned>(chosen) < static_cast<unsigned>(r),
              "action out of range");  // and >= 0
  LAMAS_CHECK(beta >= 0.0 && beta <= 1.0, "beta outside [0, 1]");
  if (r == 1) return false;  // a single action is certain whatever the response
  switch (r) {
    case 2: return internal::UpdateSModelOn<2>(p.data(), r, chosen, beta, scheme);
    case 3: return internal::UpdateSModelOn<3>(p.data(), r, chosen, beta, scheme);
    case 4: return internal::UpdateSModelOn<4>(p.data(), r, chosen, beta, scheme);
    default: return internal::UpdateSModelOn<0>(p.data(), r, chosen, beta, scheme);
  }
}

// Index of the first action whose cumulative probability exceeds u in [0, 1).
inline int SelectAction(std::span<const double> p, double u) {
  double cumulative = 0.0;
  const int last = static_cast<int>(p.size()) - 1;
  for (int j = 0; j < last; ++j) {
    cumulative += p[j];
    if (u < cumulative) return j;
  }
  return last;
}

// Greedy action (design S10): argmax, ties to the lowest index.
inline int GreedyAction(std::span<const double> p) {
  int best = 0;
  for (int j = 1; j < static_cast<int>(p.size()); ++j) {
    if (p[j] > p[best]) best = j;
  }
  return best;
}

}  // namespace lamas
