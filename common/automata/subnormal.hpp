// File: subnormal.hpp
// Products and quotients of subnormal doubles, computed exactly without the
// FPU's slow path (issue 12).
//
// An automaton that has converged keeps its losing actions' probabilities
// subnormal for good: L_R-I multiplies each by 1 - a(1 - beta) until the
// product rounds back to itself (a few units of 2^-1074 for a = 0.05), and
// the next state's entropy, read by every reinforcement, is then subnormal
// too. On x86 every multiplication or division with a subnormal operand or
// result takes a microcode assist (about 35 ns here against under 1 ns), and
// so does log2 of one inside libm (about 50 ns): measured, five sixths of a
// `lamas train` run on GG1 went there. Flushing them to zero would change the
// results; these functions return the very double the hardware returns
// (IEEE 754, round to nearest, ties to even, no flush to zero) with integer
// arithmetic, and tests compare them with the hardware operation bit for bit.
//
// Below 2^-1021 (the subnormals and the lowest normal binade) a non-negative
// double's bit pattern, read as an integer m, is its value in units of
// 2^-1074, and every such value is a double. So for t = m units and a finite
// x >= 0 whose product with t stays below 2^-1021, fl(t * x) is m * x rounded
// to the nearest integer (ties to even), in units: one 64 x 64 -> 128-bit
// multiplication and a shift.
//
// Example:
//   double q = TimesExactly(p, 0.95);   // == p * 0.95, bit for bit, for every p >= 0
#pragma once

#include <bit>
#include <cmath>
#include <cstdint>

namespace lamas {

namespace internal {
__extension__ typedef unsigned __int128 Uint128;  // GCC and Clang on 64-bit targets
inline constexpr std::uint64_t kMinNormalBits = std::uint64_t{1} << 52;  // bits of 2^-1022
inline constexpr std::uint64_t kMantissaMask = kMinNormalBits - 1;

// n / 2^shift rounded to the nearest integer, ties to even (shift in 1..127).
inline std::uint64_t RoundedShift(Uint128 n, int shift) {
  const Uint128 one = 1;
  const auto quotient = static_cast<std::uint64_t>(n >> shift);
  const Uint128 rest = n & ((one << shift) - 1);
  const Uint128 half = one << (shift - 1);
  return quotient + ((rest > half || (rest == half && (quotient & 1))) ? 1 : 0);
}

// fl(t * x) for t with bits below 2^52 (zero or subnormal, non-negative) and
// 0 <= x < 2 finite: the product is below 2^-1021, on the 2^-1074 grid.
inline double TinyTimes(double t, double x) {
  const std::uint64_t m = std::bit_cast<std::uint64_t>(t);
  const std::uint64_t xb = std::bit_cast<std::uint64_t>(x);
  const int biased = static_cast<int>(xb >> 52);  // x >= 0: no sign bit
  // x = significand * 2^(biased - 1075); a subnormal x leaves under half a unit.
  const int shift = 1075 - biased;
  if (biased == 0 || shift >= 106) return 0.0;  // m * significand < 2^105 <= half a unit
  const std::uint64_t significand = (xb & kMantissaMask) | kMinNormalBits;
  return std::bit_cast<double>(RoundedShift(static_cast<Uint128>(m) * significand, shift));
}

// fl(t / d) for t with bits below 2^52 (zero or subnormal, non-negative) and a
// normal finite d >= 1: the quotient is at most t, on the 2^-1074 grid.
inline double TinyDividedBy(double t, double d) {
  const std::uint64_t m = std::bit_cast<std::uint64_t>(t);
  const std::uint64_t db = std::bit_cast<std::uint64_t>(d);
  const std::uint64_t significand = (db & kMantissaMask) | kMinNormalBits;
  // t / d = m * 2^up / significand units, up = 1075 - biased exponent of d (<= 52).
  const int up = 1075 - static_cast<int>(db >> 52);
  if (up < -74) return 0.0;  // quotient below 2^52 / 2^127: under half a unit
  const Uint128 numerator = static_cast<Uint128>(m) << (up > 0 ? up : 0);
  const Uint128 divisor = static_cast<Uint128>(significand) << (up < 0 ? -up : 0);
  auto quotient = static_cast<std::uint64_t>(numerator / divisor);
  const Uint128 twice_rest = (numerator % divisor) * 2;
  if (twice_rest > divisor || (twice_rest == divisor && (quotient & 1))) ++quotient;
  return std::bit_cast<double>(quotient);
}

// TinyDividedBy(t, d) for one d fixed in [1, 2^53), without a division: a
// multiply by the divisor's 64-bit reciprocal, which the exact remainder then
// corrects (the divisors of Eq. (13), Hmax(r)^K, are fixed for an episode).
class TinyDivisor {
 public:
  TinyDivisor() = default;
  explicit TinyDivisor(double d) {
    const std::uint64_t db = std::bit_cast<std::uint64_t>(d);
    significand_ = (db & kMantissaMask) | kMinNormalBits;
    up_ = 1075 - static_cast<int>(db >> 52);  // 0..52 for d in [1, 2^53)
    reciprocal_ =
        static_cast<std::uint64_t>((Uint128{1} << 116) / significand_);  // in (2^63, 2^64)
  }
  // Whether d is one this class divides by: not a power of two (whose exact
  // reciprocal TimesExactly multiplies by), so that R fits in 64 bits.
  static bool Accepts(double d) {
    return std::isnormal(d) && d >= 1.0 && d < 0x1p53 &&
           (std::bit_cast<std::uint64_t>(d) & kMantissaMask) != 0;
  }

  // fl(t / d) for t with bits below 2^52 (zero or subnormal, non-negative).
  double divide(double t) const {
    const std::uint64_t m = std::bit_cast<std::uint64_t>(t);
    // t / d = m 2^up / D units. m R / 2^(116 - up), R = floor(2^116 / D), is
    // below it by less than m 2^up / 2^116 < 2^-12: its integer part is the
    // quotient's or one less.
    auto q = static_cast<std::uint64_t>((static_cast<Uint128>(m) * reciprocal_) >> (116 - up_));
    const Uint128 numerator = static_cast<Uint128>(m) << up_;
    Uint128 rest = numerator - static_cast<Uint128>(q) * significand_;
    if (rest >= significand_) {
      ++q;
      rest -= significand_;
    }
    const Uint128 twice_rest = rest * 2;
    if (twice_rest > significand_ || (twice_rest == significand_ && (q & 1))) ++q;
    return std::bit_cast<double>(q);
  }

 private:
  std::uint64_t significand_ = kMinNormalBits;
  int up_ = 52;
  std::uint64_t reciprocal_ = std::uint64_t{1} << 63;
};

// True for +0 and the positive subnormals (bits below 2^52).
inline bool IsTinyNonNegative(double t) { return std::bit_cast<std::uint64_t>(t) < kMinNormalBits; }
}  // namespace internal

// fl(t * x) for t >= 0 and x >= 0: the integer path where t is subnormal and
// the product stays on its grid (x < 2), the FPU's otherwise.
inline double TimesExactly(double t, double x) {
  return internal::IsTinyNonNegative(t) && x < 2.0 ? internal::TinyTimes(t, x) : t * x;
}

// fl(t / d) for t >= 0 and d >= 1.
inline double DividedExactly(double t, double d) {
  return internal::IsTinyNonNegative(t) && std::isnormal(d) && d >= 1.0 ? internal::TinyDividedBy(t, d)
                                                                      : t / d;
}

}  // namespace lamas
