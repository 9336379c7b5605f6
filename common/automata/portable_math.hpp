// File: portable_math.hpp
// log2 and pow built from IEEE 754 basic operations only (+, -, *, / in round
// to nearest, and bit manipulation), so every host computes the same bits
// (issue 12: results byte-identical across CPU generations).
//
// glibc picks its log2 and pow at load time from the CPU: on a machine with
// FMA it runs other code than on one without (GLIBC_TUNABLES=
// glibc.cpu.hwcaps=-FMA,-AVX2 shows it: `lamas train` on GG1 ended with
// another table hash). Every entropy (Eqs. 9, 12, 14) is a sum of p log2 p,
// and Eq. 13's denominator is log2(r)^K, so both go through these functions.
// The build turns off floating-point contraction (-ffp-contract=off, the
// top-level CMakeLists.txt), so the compiler cannot fuse a * b + c either.
//
// Log2 (the entropy's hot path), for x > 0: x = 2^E z with z in
// [sqrt(2)/2, sqrt(2)), c = j/256 the grid point nearest z (j in 181..362),
// so d = z - c is exact (Sterbenz) and r = d/c is computed as a pair rhi +
// rlo whose remainder d - rhi c is exact (c has 9 significant bits). Then
//   log2 x = E + log2 c + log2(1 + r),
// with log2 c a double-double from the table, log2(1 + r) = r/ln2 (an exact
// product pair) plus a degree-7 series, and the parts added with error-free
// sums; one rounding at the end. Where E != 0 the result is at least 1/2 in
// magnitude and r's own rounding is a hundredth of its ulp, so that branch
// (the common one: an automaton's losing probabilities) skips the pairs. The error is below 0.52 ulp (tests:
// Log2.IsWithinHalfAnUlpAndABitOfTheExtendedPrecisionLog2). Powers of two
// give their exponent exactly; subnormals are normalised in integers.
//
// Pow (off the hot path: EntropyScale caches Hmax^K), for base > 0 and a
// finite exponent: exp(e ln base) in double-double arithmetic, about 2^-100
// relative before the final rounding: it is the correctly rounded power but
// for results within that distance of a rounding boundary. Pow(b, 1) == b,
// and Pow(2, k) == 2^k for integer k.
//
// Constants (ln 2, the table) are computed at compile time by the same
// double-double routines; compile-time floating point is IEEE arithmetic too.
//
// Example:
//   double h = -p * Log2(p);          // the same bits on every host
//   double d = Pow(Log2(4.0), 1.5);   // 2^1.5 = 2.8284271247461903
#pragma once

#include <array>
#include <bit>
#include <cstdint>
#include <limits>

namespace lamas {

namespace dd {
// A double-double: the unevaluated sum hi + lo with |lo| <= ulp(hi) / 2.
struct Pair {
  double hi = 0.0;
  double lo = 0.0;
};

// a + b exactly (Knuth's two-sum).
constexpr Pair TwoSum(double a, double b) {
  const double s = a + b;
  const double b_part = s - a;
  return {s, (a - (s - b_part)) + (b - b_part)};
}

// a + b exactly, for |a| >= |b| or a == 0 (Dekker's fast two-sum).
constexpr Pair FastTwoSum(double a, double b) {
  const double s = a + b;
  return {s, b - (s - a)};
}

// a = hi + lo with hi and lo of at most 26 significant bits (Veltkamp).
constexpr Pair Split(double a) {
  const double t = 134217729.0 * a;  // 2^27 + 1
  const double hi = t - (t - a);
  return {hi, a - hi};
}

// a * b exactly without a fused multiply-add (Dekker's two-product).
constexpr Pair TwoProduct(double a, double b) {
  const double p = a * b;
  const Pair x = Split(a);
  const Pair y = Split(b);
  return {p, ((x.hi * y.hi - p) + x.hi * y.lo + x.lo * y.hi) + x.lo * y.lo};
}

constexpr Pair Add(Pair a, Pair b) {
  Pair s = TwoSum(a.hi, b.hi);
  const Pair t = TwoSum(a.lo, b.lo);
  s = FastTwoSum(s.hi, s.lo + t.hi);
  return FastTwoSum(s.hi, s.lo + t.lo);
}

constexpr Pair Mul(Pair a, Pair b) {
  const Pair p = TwoProduct(a.hi, b.hi);
  return FastTwoSum(p.hi, p.lo + (a.hi * b.lo + a.lo * b.hi));
}

constexpr Pair Div(Pair a, Pair b) {
  const double q1 = a.hi / b.hi;
  Pair rest = Add(a, Mul(b, {-q1, 0.0}));
  const double q2 = rest.hi / b.hi;
  rest = Add(rest, Mul(b, {-q2, 0.0}));
  const double q3 = rest.hi / b.hi;
  return Add(FastTwoSum(q1, q2), {q3, 0.0});
}

// 2 atanh(s) = ln((1 + s) / (1 - s)) for |s| <= 1/3, to about 2^-104.
constexpr Pair TwiceAtanh(Pair s) {
  const Pair s2 = Mul(s, s);
  Pair sum{};
  for (int k = 40; k >= 0; --k) sum = Add(Div({1.0, 0.0}, {2.0 * k + 1.0, 0.0}), Mul(sum, s2));
  return Mul(Mul(s, sum), {2.0, 0.0});
}

inline constexpr Pair kLn2 = TwiceAtanh(Div({1.0, 0.0}, {3.0, 0.0}));

// ln m for m in [1/2, 2].
constexpr Pair LnNearOne(Pair m) { return TwiceAtanh(Div(Add(m, {-1.0, 0.0}), Add(m, {1.0, 0.0}))); }

inline constexpr Pair kInverseLn2 = Div({1.0, 0.0}, kLn2);
}  // namespace dd

namespace internal {
// The grid points c: the doubles of [181/256, 362/256] on the 1/256 grid, c
// = j/256 with j in 181..362 (at most 9 significant bits), indexed by the top
// bits of their pattern: (bits(c) >> 44) - (bits(181/256) >> 44). Points below
// 1 use every other slot (their binade's 1/256 grid is every other 2^-44 of
// the pattern); the unused slots stay zero.
inline constexpr int kLog2FirstPoint = 181;
inline constexpr int kLog2LastPoint = 362;
inline constexpr std::uint64_t kLog2FirstSlot = std::bit_cast<std::uint64_t>(181 / 256.0) >> 44;

struct Log2Point {
  double inverse = 0.0;  // fl(256 / j)
  double log2_hi = 0.0;  // log2(j/256) = log2_hi + log2_lo
  double log2_lo = 0.0;
};

using Log2Table = std::array<Log2Point, (std::bit_cast<std::uint64_t>(362 / 256.0) >> 44) - kLog2FirstSlot + 1>;

constexpr Log2Table MakeLog2Table() {
  Log2Table table{};
  for (int j = kLog2FirstPoint; j <= kLog2LastPoint; ++j) {
    const double c = j / 256.0;
    const dd::Pair log2 = dd::Div(dd::LnNearOne({c, 0.0}), dd::kLn2);
    table[(std::bit_cast<std::uint64_t>(c) >> 44) - kLog2FirstSlot] = {256.0 / j, log2.hi, log2.lo};
  }
  return table;
}

inline constexpr Log2Table kLog2Table = MakeLog2Table();
// 1/ln2 = kInverseLn2Head (32 significant bits) + kInverseLn2Rest.
inline constexpr double kInverseLn2Head =
    std::bit_cast<double>(std::bit_cast<std::uint64_t>(dd::kInverseLn2.hi) & ~std::uint64_t{0x1fffff});
inline constexpr double kInverseLn2Rest = (dd::kInverseLn2.hi - kInverseLn2Head) + dd::kInverseLn2.lo;
inline constexpr std::uint64_t kSqrt2Mantissa = 0x6a09e667f3bcdULL;  // sqrt(2) = 1 + m 2^-52, rounded down

double Log2Special(double x);  // x <= 0, infinite or NaN
}  // namespace internal

// log2 x, within 0.52 ulp, the same bits on every IEEE 754 host.
inline double Log2(double x) {
  std::uint64_t bits = std::bit_cast<std::uint64_t>(x);
  // Positive finite x has bits in [1, 0x7fefffffffffffff]; zero, negatives, inf and NaN fall out.
  if (bits - 1 >= 0x7fefffffffffffffULL) [[unlikely]] return internal::Log2Special(x);
  int exponent = static_cast<int>(bits >> 52) - 1023;
  if (bits < (std::uint64_t{1} << 52)) {  // subnormal: shift the leading bit up to bit 52
    const int shift = std::countl_zero(bits) - 11;
    bits <<= shift;  // the normal double x 2^shift, with the exponent field 1
    exponent = -1022 - shift;
  }
  const std::uint64_t mantissa = bits & ((std::uint64_t{1} << 52) - 1);
  // z in [sqrt(2)/2, sqrt(2)): z = 1.m, halved when 1.m >= sqrt(2).
  const std::uint64_t high = mantissa > internal::kSqrt2Mantissa ? 1 : 0;
  exponent += static_cast<int>(high);
  const std::uint64_t z_bits = mantissa | ((0x3ffULL - high) << 52);
  // c = z rounded to the 1/256 grid, on the pattern: 2^-44 of the mantissa per 1/256 in [1, 2),
  // 2^-45 in [1/2, 1) (a carry into the exponent makes 1).
  const int cut = 44 + static_cast<int>(high);
  const std::uint64_t c_bits = (z_bits + (std::uint64_t{1} << (cut - 1))) & ~((std::uint64_t{1} << cut) - 1);
  const internal::Log2Point& point = internal::kLog2Table[(c_bits >> 44) - internal::kLog2FirstSlot];
  const double z = std::bit_cast<double>(z_bits);
  const double c = std::bit_cast<double>(c_bits);
  const double d = z - c;  // exact: |d| <= 1/512 and c/2 <= z <= 2c
  const double rhi = d * point.inverse;  // r = d / c within 2^-52 relative
  const double r2 = rhi * rhi;
  const double series =
      r2 * ((-0.5 + rhi * (1.0 / 3)) + r2 * (-0.25 + rhi * 0.2) + (r2 * r2) * (-1.0 / 6 + rhi * (1.0 / 7)));
  if (exponent != 0) {
    // |log2 x| >= 1/2: r's error and r/ln2's rounding stay under 2^-60, a hundredth of an ulp.
    // |E| >= 1 > |log2_hi|, so the fast two-sum is exact.
    const dd::Pair head = dd::FastTwoSum(static_cast<double>(exponent), point.log2_hi);
    return head.hi + ((head.lo + point.log2_lo) + dd::kInverseLn2.hi * (rhi + series));
  }
  // r = d / c as rhi + rlo; d - rhi c is exact: split rhi into 44 + 9 bits, each product exact.
  const double r_top = std::bit_cast<double>(std::bit_cast<std::uint64_t>(rhi) & ~std::uint64_t{0x1ff});
  const double rlo = ((d - r_top * c) - (rhi - r_top) * c) * point.inverse;
  // log2(1 + r) = r/ln2 + (-r^2/2 + r^3/3 - ... + r^7/7)/ln2. r/ln2 as an exact pair: the top
  // 21 bits of rhi times the 32-bit head of 1/ln2 is exact.
  const double r_head = std::bit_cast<double>(std::bit_cast<std::uint64_t>(rhi) & ~std::uint64_t{0xffffffff});
  const double p = r_head * internal::kInverseLn2Head;
  const double p_lo = (rhi - r_head) * internal::kInverseLn2Head + rhi * internal::kInverseLn2Rest;
  const double tail = point.log2_lo + p_lo + dd::kInverseLn2.hi * (rlo + series);
  // log2_hi + p with its error kept: |p| < |log2_hi| unless log2_hi = 0 (c = 1), so the fast
  // two-sum is exact.
  const dd::Pair sum = dd::FastTwoSum(point.log2_hi, p);
  return sum.hi + (sum.lo + tail);
}

// base^exponent for base > 0 and a finite exponent, the same bits on every host.
double Pow(double base, double exponent);

}  // namespace lamas
