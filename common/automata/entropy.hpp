// File: entropy.hpp
// Shannon entropy of an automaton's action-probability vector in bits (seed paper
// Eqs. 9, 12, 14; design S3, S9). Local entropy H(s) is maximal, log2(r), for the
// uniform vector and 0 for a unit vector; general entropy is the mean local
// entropy over all automata.
#pragma once

#include <bit>
#include <cstdint>
#include <span>
#include <type_traits>

#include "common/automata/portable_math.hpp"

namespace lamas {

namespace internal {
// x * log2(x) for the subnormal x of fewer than kTinyEntropyUnits units of
// 2^-1074 (subnormal.hpp), indexed by x's bits: the same expression, computed
// once. A converged automaton's losing actions sit there for good, and both
// log2 and the product take the FPU's slow path on them.
inline constexpr std::uint64_t kTinyEntropyUnits = 4096;
const double* TinyEntropyTerms();

// x * log2(x) for x > 0, bit for bit. x = 1 (a converged automaton's chosen
// action) is 1 * (+0) = +0 (Log2.GivesPowersOfTwoTheirExponentExactly), which
// Log2 would reach by its longest path.
inline double XLog2X(double x) {
  const std::uint64_t units = std::bit_cast<std::uint64_t>(x);
  if (units < kTinyEntropyUnits) return TinyEntropyTerms()[units];
  return x == 1.0 ? 0.0 : x * Log2(x);
}

// r an int or a std::integral_constant (unrolled); the same operations either way.
template <class Size>
inline double EntropyBitsOf(const double* p, Size r) {
  double h = 0.0;
  for (int j = 0; j < r; ++j) {
    if (p[j] > 0.0) h -= XLog2X(p[j]);
  }
  return h;
}
}  // namespace internal

inline double EntropyBits(std::span<const double> p) {
  switch (p.size()) {
    case 2: return internal::EntropyBitsOf(p.data(), std::integral_constant<int, 2>{});
    case 3: return internal::EntropyBitsOf(p.data(), std::integral_constant<int, 3>{});
    case 4: return internal::EntropyBitsOf(p.data(), std::integral_constant<int, 4>{});
    default: return internal::EntropyBitsOf(p.data(), static_cast<int>(p.size()));
  }
}

inline double MaxEntropyBits(int num_actions) { return Log2(static_cast<double>(num_actions)); }

}  // namespace lamas
