// Log2 and Pow (portable_math.hpp) against the extended-precision log2l and
// powl of the test host (64-bit significands on x86-64, so their own error is
// about 2^-11 of a double's ulp), and pinned for identity: the pinned hashes
// are the bits every IEEE 754 host must compute.
#include "common/automata/portable_math.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "common/core/counter_rng.hpp"
#include "common/core/sha256.hpp"

namespace lamas {
namespace {

std::uint64_t Bits(double x) { return std::bit_cast<std::uint64_t>(x); }
double FromBits(std::uint64_t b) { return std::bit_cast<double>(b); }

// splitmix64 (the project's Mix64 over a Weyl sequence): a fixed input stream, the same on every host.
struct SplitMix {
  std::uint64_t state;
  std::uint64_t operator()() { return Mix64(state += 0x9e3779b97f4a7c15ULL); }
};

// |computed - reference| in units of the last place of the double nearest the reference.
long double UlpError(double computed, long double reference) {
  const double nearest = static_cast<double>(reference);
  int exponent = 0;
  std::frexp(nearest == 0.0 ? std::numeric_limits<double>::min() : nearest, &exponent);
  const long double ulp = std::ldexp(1.0L, std::max(exponent - 53, -1074));
  return std::fabs(static_cast<long double>(computed) - reference) / ulp;
}

bool ExtendedPrecisionIsAvailable() { return std::numeric_limits<long double>::digits >= 64; }

// The inputs the accuracy and pin tests share: every binade, probabilities,
// the neighbourhood of 1, the table's grid cell edges, and subnormals.
std::vector<double> Log2Inputs() {
  std::vector<double> xs;
  SplitMix rng{12};
  for (int i = 0; i < 400'000; ++i) {  // any positive finite double
    const std::uint64_t b = rng() & 0x7fffffffffffffffULL;
    if (b != 0 && b < 0x7ff0000000000000ULL) xs.push_back(FromBits(b));
  }
  for (int i = 0; i < 400'000; ++i) xs.push_back(static_cast<double>((rng() >> 11) + 1) * 0x1p-53);  // (0, 1]
  for (int k = -20'000; k <= 20'000; ++k) xs.push_back(1.0 + k * 0x1p-52);                            // ulps from 1
  for (int i = 0; i < 100'000; ++i) {
    const double t = static_cast<double>(rng() >> 11) * 0x1p-53;  // [0, 1)
    xs.push_back(1.0 + (t - 0.5) * 0x1p-4);                        // within 1/32 of 1
    xs.push_back(std::ldexp(1.0 - t * 0x1p-20, -static_cast<int>(rng() % 60)));
  }
  for (int j = 2 * 45 - 1; j <= 2 * 91 + 1; j += 2) {  // cell edges (j/128) and their neighbours
    for (int k = -64; k <= 64; ++k) {
      for (int e : {-3, 0, 1, 7}) xs.push_back(std::ldexp(j / 128.0 + k * 0x1p-53, e));
    }
  }
  for (int i = 0; i < 50'000; ++i) xs.push_back(FromBits(rng() % (std::uint64_t{1} << 52) + 1));  // subnormals
  for (int r = 1; r <= 1024; ++r) xs.push_back(r);
  return xs;
}

TEST(Log2, IsWithinHalfAnUlpAndABitOfTheExtendedPrecisionLog2) {
  if (!ExtendedPrecisionIsAvailable()) GTEST_SKIP() << "long double has under 64 significant bits here";
  long double worst = 0;
  double worst_x = 0;
  for (double x : Log2Inputs()) {
    const long double error = UlpError(Log2(x), log2l(static_cast<long double>(x)));
    if (error > worst) {
      worst = error;
      worst_x = x;
    }
  }
  EXPECT_LT(worst, 0.52L) << "at x = " << std::hexfloat << worst_x;
  EXPECT_GT(worst, 0.4L) << "the inputs never came near a rounding boundary: the test saw too little";
}

TEST(Log2, GivesPowersOfTwoTheirExponentExactly) {
  for (int k = -1074; k <= 1023; ++k) ASSERT_EQ(Log2(std::ldexp(1.0, k)), k) << k;
  EXPECT_EQ(Bits(Log2(1.0)), Bits(0.0));  // +0, not -0
}

TEST(Log2, KeepsTheOrderOfItsArgumentsAcrossTheTablesCellEdges) {
  for (int j = 2 * 45 - 1; j <= 2 * 91 + 1; j += 2) {
    for (int e : {-1, 0, 1}) {
      double x = std::ldexp(j / 128.0, e);
      for (int k = 0; k < 200; ++k) x = std::nextafter(x, 0.0);
      double previous = Log2(x);
      for (int k = 0; k < 400; ++k) {
        x = std::nextafter(x, 4.0);
        const double now = Log2(x);
        ASSERT_GE(now, previous) << std::hexfloat << x;
        previous = now;
      }
    }
  }
}

TEST(Log2, AnswersZeroNegativeInfiniteAndNaNLikeTheStandard) {
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(Log2(0.0), -inf);
  EXPECT_EQ(Log2(-0.0), -inf);
  EXPECT_EQ(Log2(inf), inf);
  EXPECT_TRUE(std::isnan(Log2(-1.0)));
  EXPECT_TRUE(std::isnan(Log2(-inf)));
  EXPECT_TRUE(std::isnan(Log2(std::numeric_limits<double>::quiet_NaN())));
  EXPECT_EQ(Log2(std::numeric_limits<double>::denorm_min()), -1074.0);
  EXPECT_EQ(Log2(std::numeric_limits<double>::max()), 1024.0);  // 1024 - 2^-53 log2(e)... rounds to 1024
}

std::string HashOfBits(const std::vector<double>& values) {
  Sha256 sha;
  sha.update_doubles(values);
  return sha.hex_digest();
}

// The bits of Log2 over the inputs above: every host must compute these (a
// host whose arithmetic differs, or a change to the algorithm, fails here).
TEST(Log2, ComputesThePinnedBitsOnEveryHost) {
  std::vector<double> out;
  for (double x : Log2Inputs()) out.push_back(Log2(x));
  EXPECT_EQ(HashOfBits(out), "4c5fa8b494a733a6cbcd2b97d5459c89a8f52144c7161270f97a85fc05f4c151");
}

// Pow's arguments in the engine: Hmax = log2(r) for r = 2..256, K from 0 to 20
// (Experiment 9 grows K per episode); and some others in (0, 1000).
std::vector<std::pair<double, double>> PowInputs() {
  std::vector<std::pair<double, double>> in;
  for (int r = 2; r <= 256; ++r) {
    for (int k = 0; k <= 400; ++k) in.emplace_back(Log2(r), k / 20.0);
  }
  SplitMix rng{99};
  for (int i = 0; i < 100'000; ++i) {
    const double base = static_cast<double>((rng() >> 11) + 1) * 0x1p-53 * 1000.0;
    const double exponent = (static_cast<double>(rng() >> 11) * 0x1p-53 - 0.5) * 40.0;
    in.emplace_back(base, exponent);
  }
  return in;
}

TEST(Pow, IsWithinHalfAnUlpAndABitOfTheExtendedPrecisionPow) {
  if (!ExtendedPrecisionIsAvailable()) GTEST_SKIP() << "long double has under 64 significant bits here";
  long double worst = 0;
  for (const auto& [base, exponent] : PowInputs()) {
    const long double reference = powl(static_cast<long double>(base), static_cast<long double>(exponent));
    worst = std::max(worst, UlpError(Pow(base, exponent), reference));
  }
  EXPECT_LT(worst, 0.501L);
}

TEST(Pow, ReturnsTheBaseForExponentOneAndExactPowersOfTwo) {
  for (const auto& [base, exponent] : PowInputs()) ASSERT_EQ(Pow(base, 1.0), base) << base;
  for (int k = -1022; k <= 1023; ++k) ASSERT_EQ(Pow(2.0, k), std::ldexp(1.0, k)) << k;
  EXPECT_EQ(Pow(Log2(4.0), 2.0), 4.0);
  EXPECT_EQ(Pow(3.0, 0.0), 1.0);
  EXPECT_EQ(Pow(1.0, 1e300), 1.0);
  EXPECT_EQ(Pow(8.0, 1000.0), std::numeric_limits<double>::infinity());
  EXPECT_EQ(Pow(0.5, 2000.0), 0.0);
}

TEST(Pow, ComputesThePinnedBitsOnEveryHost) {
  std::vector<double> out;
  for (const auto& [base, exponent] : PowInputs()) out.push_back(Pow(base, exponent));
  EXPECT_EQ(HashOfBits(out), "8eedd182bbdf31a771b866e2c25802f1831c6fa870829c4492a813976fab5893");
}

}  // namespace
}  // namespace lamas
