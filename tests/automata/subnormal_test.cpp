// The integer paths for subnormal probabilities (subnormal.hpp, entropy.hpp)
// against the FPU: the hardware's product, quotient and log2 are the oracle,
// bit for bit, over millions of drawn operands, the rounding ties and the
// edges of the grid.
#include "common/automata/subnormal.hpp"

#include <gtest/gtest.h>

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "common/automata/entropy.hpp"
#include "common/automata/reinforcement.hpp"
#include "common/automata/s_model.hpp"

namespace lamas {
namespace {

std::uint64_t Bits(double x) { return std::bit_cast<std::uint64_t>(x); }
double FromBits(std::uint64_t b) { return std::bit_cast<double>(b); }

// The FPU's operations, kept out of the compiler's constant folding.
double HardwareProduct(double a, double b) {
  volatile double x = a;
  volatile double y = b;
  return x * y;
}
double HardwareQuotient(double a, double b) {
  volatile double x = a;
  volatile double y = b;
  return x / y;
}

// A subnormal (or zero) drawn log-uniformly over its 52 bits, so small unit
// counts (where the automata get stuck) are as likely as large ones.
double DrawTiny(std::mt19937_64& rng) {
  const int width = static_cast<int>(rng() % 53);  // 0..52 bits
  const std::uint64_t units = width == 0 ? 0 : (rng() >> (64 - width));
  return FromBits(units);
}

TEST(Subnormal, IntegerProductIsTheHardwareProductBitForBit) {
  std::mt19937_64 rng(20261220);
  std::uniform_real_distribution<double> factor(0.0, 2.0);
  std::uniform_real_distribution<double> near_one(-1e-12, 1e-12);
  int compared = 0;
  for (int i = 0; i < 2'000'000; ++i) {
    const double t = DrawTiny(rng);
    double x = 0.0;
    switch (i % 5) {
      case 0: x = factor(rng); break;                                    // anywhere in [0, 2)
      case 1: x = 1.0 + near_one(rng); break;                            // a renormalisation
      case 2: x = std::ldexp(factor(rng), -static_cast<int>(rng() % 60)); break;  // small rewards
      case 3: x = FromBits(rng() % (std::uint64_t{1} << 52)); break;    // subnormal x
      case 4: x = std::ldexp(static_cast<double>(rng() % 8 + 1), -3); break;  // k/8: exact ties
    }
    ASSERT_EQ(Bits(internal::TinyTimes(t, x)), Bits(HardwareProduct(t, x)))
        << "t units " << Bits(t) << ", x " << x;
    ++compared;
  }
  // The grid's edges: the largest subnormal, into the lowest normal binade.
  const double largest = FromBits((std::uint64_t{1} << 52) - 1);
  for (double x : {0.0, 0.5, 1.0, std::nextafter(1.0, 2.0), 1.5, std::nextafter(2.0, 0.0)}) {
    EXPECT_EQ(Bits(internal::TinyTimes(largest, x)), Bits(HardwareProduct(largest, x))) << x;
    ++compared;
  }
  EXPECT_EQ(compared, 2'000'006);
}

TEST(Subnormal, TiesRoundToEven) {
  // 3 units * 0.5 = 1.5 -> 2; 5 units * 0.5 = 2.5 -> 2; 7 * 0.5 = 3.5 -> 4.
  EXPECT_EQ(Bits(internal::TinyTimes(FromBits(3), 0.5)), 2u);
  EXPECT_EQ(Bits(internal::TinyTimes(FromBits(5), 0.5)), 2u);
  EXPECT_EQ(Bits(internal::TinyTimes(FromBits(7), 0.5)), 4u);
  EXPECT_EQ(Bits(internal::TinyDividedBy(FromBits(5), 2.0)), 2u);
  EXPECT_EQ(Bits(internal::TinyDividedBy(FromBits(7), 2.0)), 4u);
  // Where L_R-I with a = 0.05 gets stuck: 9 units * 0.05 rounds to 0, so q - a q stays 9 units;
  // 10 units * 0.05 (the double is a little above 0.05) rounds to 1.
  EXPECT_EQ(Bits(internal::TinyTimes(FromBits(9), 0.05)), 0u);
  EXPECT_EQ(Bits(internal::TinyTimes(FromBits(10), 0.05)), 1u);
}

TEST(Subnormal, IntegerQuotientIsTheHardwareQuotientBitForBit) {
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> mantissa(1.0, 2.0);
  int compared = 0;
  for (int i = 0; i < 1'000'000; ++i) {
    const double t = DrawTiny(rng);
    double d = 1.0;
    switch (i % 4) {
      case 0: d = mantissa(rng); break;
      case 1: d = std::ldexp(mantissa(rng), static_cast<int>(rng() % 140)); break;  // past the 2^-74 cut
      case 2: d = Pow(Log2(3.0), static_cast<double>(rng() % 12) / 2.0); break;  // Hmax(3)^K
      case 3: d = std::ldexp(1.0, static_cast<int>(rng() % 8)); break;                   // exact halvings
    }
    ASSERT_EQ(Bits(internal::TinyDividedBy(t, d)), Bits(HardwareQuotient(t, d)))
        << "t units " << Bits(t) << ", d " << d;
    ++compared;
  }
  EXPECT_EQ(compared, 1'000'000);
}

// The reciprocal's quotient against the hardware's, for Eq. (13)'s divisors
// Hmax(r)^K and any other d it accepts, at the extremes of m and at exact ties.
TEST(Subnormal, AFixedDivisorsReciprocalGivesTheHardwareQuotientBitForBit) {
  std::mt19937_64 rng(29);
  std::uniform_real_distribution<double> mantissa(1.0, 2.0);
  std::vector<double> divisors;
  for (int r = 3; r < 16; ++r) {
    for (int k2 = 1; k2 <= 20; ++k2)
      divisors.push_back(Pow(Log2(static_cast<double>(r)), k2 / 2.0));
  }
  for (int i = 0; i < 400; ++i)
    divisors.push_back(std::ldexp(mantissa(rng), static_cast<int>(rng() % 53)));
  for (int k = 1; k < 16; ++k) {  // significands with many trailing zeros: exact ties exist
    for (int e = 0; e <= 52; e += 4) divisors.push_back(std::ldexp(1.0 + k / 16.0, e));
  }
  divisors.push_back(std::nextafter(2.0, 0.0));
  divisors.push_back(std::nextafter(0x1p53, 0.0));
  divisors.push_back(std::nextafter(1.0, 2.0));
  int accepted = 0;
  int ties = 0;
  for (const double d : divisors) {
    if (!internal::TinyDivisor::Accepts(d)) continue;
    ++accepted;
    const internal::TinyDivisor divisor(d);
    // t / d = m 2^(52 - e) / D units (d = D 2^(e - 52), D = c 2^z with c odd) is
    // o + 1/2 exactly for m = (2o + 1) c 2^(z + e - 53).
    const std::uint64_t significand =
        (Bits(d) & internal::kMantissaMask) | internal::kMinNormalBits;
    const int exponent = static_cast<int>(Bits(d) >> 52) - 1023;
    const int zeros = std::countr_zero(significand);
    const int shift = zeros + exponent - 53;
    for (int j = 0; j < 3000; ++j) {
      double t = DrawTiny(rng);
      if (j < 16) t = FromBits((std::uint64_t{1} << 52) - 1 - j);  // the largest subnormals
      if (j >= 16 && j < 32) t = FromBits(static_cast<std::uint64_t>(j - 16));
      if (j >= 32 && j < 64 && shift >= 0) {
        const std::uint64_t odd = 2 * static_cast<std::uint64_t>(rng() % 1024) + 1;
        const std::uint64_t c = significand >> zeros;
        if (shift < 52 && c < (std::uint64_t{1} << 52) / odd &&
            (odd * c) < ((std::uint64_t{1} << 52) >> shift)) {
          t = FromBits((odd * c) << shift);
          ++ties;
        }
      }
      ASSERT_EQ(Bits(divisor.divide(t)), Bits(HardwareQuotient(t, d)))
          << "t units " << Bits(t) << ", d " << d;
      ASSERT_EQ(Bits(divisor.divide(t)), Bits(internal::TinyDividedBy(t, d)));
    }
  }
  EXPECT_GT(accepted, 600);
  EXPECT_GT(ties, 2000);
  EXPECT_FALSE(internal::TinyDivisor::Accepts(2.0));  // powers of two take the exact reciprocal
  EXPECT_FALSE(internal::TinyDivisor::Accepts(0.75));
  EXPECT_FALSE(internal::TinyDivisor::Accepts(0x1p53 + 2.0));
}

TEST(Subnormal, ExactOperationsEqualTheOperatorsOnEveryOperandTheyAccept) {
  // Normal operands and factors of 2 or more take the FPU's path: the same values.
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> any(0.0, 4.0);
  for (int i = 0; i < 200'000; ++i) {
    const double t = i % 2 == 0 ? DrawTiny(rng) : any(rng) * 1e-300 * static_cast<double>(i % 7);
    const double x = any(rng);
    ASSERT_EQ(Bits(TimesExactly(t, x)), Bits(HardwareProduct(t, x))) << t << " * " << x;
    const double d = 1.0 + any(rng);
    ASSERT_EQ(Bits(DividedExactly(t, d)), Bits(HardwareQuotient(t, d))) << t << " / " << d;
    ASSERT_EQ(Bits(DividedExactly(t, 0.5)), Bits(HardwareQuotient(t, 0.5))) << t << " / 0.5";
  }
}

TEST(Entropy, TinyTermTableEqualsTheDirectComputation) {
  for (std::uint64_t units = 1; units < internal::kTinyEntropyUnits + 100; ++units) {
    volatile double x = FromBits(units);
    const double direct = x * Log2(x);
    ASSERT_EQ(Bits(internal::XLog2X(FromBits(units))), Bits(direct)) << units;
  }
}

// XLog2X(1) returns +0 at once instead of taking Log2's longest path.
TEST(Entropy, ACertainActionsTermIsTheZeroTheFullLog2Gives) {
  volatile double one = 1.0;
  EXPECT_EQ(Bits(internal::XLog2X(1.0)), Bits(one * Log2(one)));
  EXPECT_EQ(Bits(internal::XLog2X(1.0)), 0u);  // +0, not -0
  for (const double near :
       {std::nextafter(1.0, 0.0), std::nextafter(std::nextafter(1.0, 0.0), 0.0), 0.999}) {
    volatile double x = near;
    EXPECT_EQ(Bits(internal::XLog2X(near)), Bits(x * Log2(x))) << near;
  }
  // A converged automaton: its entropy, the sum of the tiny terms, as the plain sum gives it.
  const std::vector<double> converged = {FromBits(7), 1.0, FromBits(0), FromBits(4095)};
  double plain = 0.0;
  for (double v : converged) {
    volatile double x = v;
    if (x > 0.0) plain -= x * Log2(x);
  }
  EXPECT_EQ(Bits(EntropyBits(converged)), Bits(plain));
  EXPECT_GT(EntropyBits(converged), 0.0);
}

// Eq. (7) and the renormalisation with the FPU only: the update as it was
// written before the integer paths.
void PlainUpdate(std::vector<double>& p, int chosen, double beta, const LinearScheme& scheme) {
  const int r = static_cast<int>(p.size());
  const double reward = scheme.a * (1.0 - beta);
  std::vector<double> q(p.size());
  double sum = 0.0;
  for (int j = 0; j < r; ++j) {
    double v = p[j];
    if (scheme.b == 0.0) {
      v += j == chosen ? reward * (1.0 - v) : -reward * v;
    } else {
      const double penalty = scheme.b * beta;
      const double spread = penalty / (r - 1);
      if (j == chosen) {
        v += reward * (1.0 - v) - penalty * v;
      } else {
        v += -reward * v + spread - penalty * v;
      }
    }
    q[j] = v < 0.0 ? 0.0 : (v > 1.0 ? 1.0 : v);
    sum += q[j];
  }
  const double inverse = 1.0 / sum;
  for (int j = 0; j < r; ++j) p[j] = q[j] * inverse;
}

double PlainEntropy(const std::vector<double>& p) {
  double h = 0.0;
  for (double v : p) {
    volatile double x = v;
    if (x > 0.0) h -= x * Log2(x);
  }
  return h;
}

// Automata driven into the subnormal regime and kept there (a favourable
// action chosen again and again, now and then another), for every action count
// the grid games use and beyond, L_R-I and L_R-P: every value and every entropy
// equal the plain arithmetic's after every update.
TEST(SModel, UpdatesIntoAndThroughTheSubnormalsAreBitIdenticalToThePlainArithmetic) {
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int subnormal_values_seen = 0;
  for (const LinearScheme scheme : {LinearScheme::RewardInaction(0.05), LinearScheme::RewardInaction(0.3),
                                    LinearScheme::RewardEpsilonPenalty(0.1, 1e-6)}) {
    for (int r = 2; r <= 6; ++r) {
      std::vector<double> engine(r, 1.0 / r);
      std::vector<double> plain = engine;
      for (int step = 0; step < 40'000; ++step) {
        const int chosen = unit(rng) < 0.9999 ? 0 : static_cast<int>(rng() % r);
        const double beta = step % 3 == 0 ? unit(rng) : 0.0;
        UpdateSModel(engine, chosen, beta, scheme);
        PlainUpdate(plain, chosen, beta, scheme);
        for (int j = 0; j < r; ++j) {
          ASSERT_EQ(Bits(engine[j]), Bits(plain[j])) << scheme.name() << " r " << r << " step " << step;
          if (plain[j] > 0.0 && plain[j] < std::numeric_limits<double>::min()) ++subnormal_values_seen;
        }
        ASSERT_EQ(Bits(EntropyBits(engine)), Bits(PlainEntropy(plain))) << "r " << r << " step " << step;
      }
    }
  }
  EXPECT_GT(subnormal_values_seen, 100'000);  // the regime the integer paths are for was reached
}

// r values at or near the L_R-I fixed point for reward w: the chosen action 1
// (one time in 16 one ulp below), each other +0, a subnormal m units with m w
// near 1/2, a few units, any subnormal, or one of the smallest normals.
std::vector<double> DrawNearTheFixedPoint(std::mt19937_64& rng, int r, int chosen, double w) {
  std::vector<double> p(r);
  for (int j = 0; j < r; ++j) {
    if (j == chosen) continue;
    const int kind = static_cast<int>(rng() % 6);
    double units = 0.0;
    if (kind == 0) {
      units = 0.0;
    } else if (kind <= 2 && w > 0.0) {  // around the bound: m w near 1/2
      units = std::floor(0.5 / w) + static_cast<double>(static_cast<int>(rng() % 5) - 2);
    } else if (kind == 3) {
      units = static_cast<double>(rng() % 16);
    } else if (kind == 4) {
      units = static_cast<double>(rng() >> 12);  // anywhere among the subnormals
    } else {
      units = static_cast<double>(internal::kMinNormalBits + rng() % 4);  // the smallest normals
    }
    p[j] = FromBits(static_cast<std::uint64_t>(units < 0.0 ? 0.0 : units));
  }
  p[chosen] = rng() % 16 == 0 ? std::nextafter(1.0, 0.0) : 1.0;
  return p;
}

// UpdateSModel returns false only after proving that L_R-I changes nothing
// (RewardInactionKeeps: a certain chosen action, the others +0 or subnormal
// m units with fl(m w) < 0.49). Over vectors drawn at that fixed point and
// around its edges (m w just below and above 1/2, the smallest normals, a
// chosen action one ulp below 1, w = 0 and w = a), for 2 to 6 actions: the
// engine's values always equal the plain arithmetic's, and wherever it
// returned false the plain arithmetic left every bit as it was. Both answers
// must occur, or the skip was never taken (or never declined).
TEST(SModel, AnUpdateProvedToChangeNothingIsTheIdentityOfThePlainArithmetic) {
  std::mt19937_64 rng(2024);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int kept = 0;
  int declined_unchanged = 0;
  int changed = 0;
  for (int trial = 0; trial < 400'000; ++trial) {
    const int r = 2 + static_cast<int>(rng() % 5);
    const double a = std::array<double, 3>{0.05, 0.3, 1.0}[rng() % 3];
    const LinearScheme scheme = LinearScheme::RewardInaction(a);
    const int pick = static_cast<int>(rng() % 8);
    const double beta = pick == 0 ? 0.0 : (pick == 1 ? 1.0 : unit(rng));
    const double w = scheme.a * (1.0 - beta);
    const int chosen = static_cast<int>(rng() % r);
    const std::vector<double> p = DrawNearTheFixedPoint(rng, r, chosen, w);
    std::vector<double> engine = p;
    std::vector<double> plain = p;
    const bool may_change = UpdateSModel(engine, chosen, beta, scheme);
    PlainUpdate(plain, chosen, beta, scheme);
    bool plain_changed = false;
    for (int j = 0; j < r; ++j) {
      ASSERT_EQ(Bits(engine[j]), Bits(plain[j]))
          << "r " << r << " a " << a << " beta " << beta << " j " << j;
      plain_changed = plain_changed || Bits(plain[j]) != Bits(p[j]);
    }
    if (!may_change) {
      ASSERT_FALSE(plain_changed) << "claimed unchanged: r " << r << " a " << a << " beta " << beta;
      ++kept;
    } else if (plain_changed) {
      ++changed;
    } else {
      ++declined_unchanged;  // a fixed point the conservative test does not prove
    }
  }
  EXPECT_GT(kept, 20'000);
  EXPECT_GT(changed, 20'000);
  EXPECT_GT(declined_unchanged, 0);
}

// The engine proves an update's fixed point when the action is drawn, before
// its signal, with RewardInactionFixedPoint for the largest reward a (beta =
// 0): its bound is the least m with fl(m a) >= 0.49, its answer is
// RewardInactionKeeps's for that reward (a -0, which the update turns into
// +0, included), and what it keeps, the update with every beta keeps, bit
// for bit. Both answers must occur.
TEST(SModel, AFixedPointProvedForTheLargestRewardIsOneForEverySignal) {
  std::mt19937_64 rng(77);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int kept = 0;
  int declined = 0;
  for (const double a : {0.05, 0.3, 1.0, 1e-3}) {
    const internal::RewardInactionFixedPoint fixed(a);
    ASSERT_GT(fixed.bound(), 0u);
    EXPECT_LT(static_cast<double>(fixed.bound() - 1) * a, 0.49) << a;
    if (fixed.bound() < internal::kMinNormalBits) {
      EXPECT_GE(static_cast<double>(fixed.bound()) * a, 0.49) << a;
    }
    const LinearScheme scheme = LinearScheme::RewardInaction(a);
    for (int trial = 0; trial < 50'000; ++trial) {
      const int r = 2 + static_cast<int>(rng() % 5);
      const int chosen = static_cast<int>(rng() % r);
      std::vector<double> p = DrawNearTheFixedPoint(rng, r, chosen, a);
      if (rng() % 32 == 0) p[(chosen + 1) % r] = -0.0;
      const bool keeps = fixed.keeps(p.data(), r, chosen);
      ASSERT_EQ(keeps, internal::RewardInactionKeeps(p.data(), r, chosen, a))
          << "a " << a << " r " << r;
      if (!keeps) {
        ++declined;
        continue;
      }
      ++kept;
      for (const double beta : {0.0, unit(rng), 1.0}) {
        std::vector<double> plain = p;
        PlainUpdate(plain, chosen, beta, scheme);
        for (int j = 0; j < r; ++j)
          ASSERT_EQ(Bits(plain[j]), Bits(p[j])) << "a " << a << " beta " << beta;
      }
    }
  }
  EXPECT_GT(kept, 10'000);
  EXPECT_GT(declined, 10'000);
}

// What lets the engine take an L_R-I signal of a subnormal next entropy as 0
// (la_learner.cpp): the update reads beta only as a (1 - beta), and 1 - beta
// rounds to 1 for every beta <= 2^-54, so every such beta gives the update of
// beta = 0. Not so for 2^-53, nor for a penalty scheme, which reads b beta.
TEST(SModel, ARewardInactionUpdateIsTheSameForEverySignalUpToTwoToTheMinus54) {
  std::mt19937_64 rng(31);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const LinearScheme lri = LinearScheme::RewardInaction(0.05);
  const LinearScheme lrep = LinearScheme::RewardEpsilonPenalty(0.05, 0.1);
  const std::vector<double> tiny_betas = {
      FromBits(1), FromBits(12345), FromBits((std::uint64_t{1} << 52) - 1), 0x1p-1022, 1e-300,
      1e-30,       0x1p-54};
  int lri_differs_at_2_53 = 0;
  int lrep_differs = 0;
  for (int i = 0; i < 20'000; ++i) {
    const int r = 2 + static_cast<int>(rng() % 3);
    std::vector<double> p(r);
    double sum = 0.0;
    for (double& v : p) sum += (v = unit(rng) + (i % 5 == 0 ? 0.0 : 1e-300));
    for (double& v : p) v /= sum;
    if (i % 3 == 0) {  // a converged automaton: one certain action, the others subnormal
      for (double& v : p) v = DrawTiny(rng);
      p[rng() % r] = 1.0;
    }
    const int chosen = static_cast<int>(rng() % r);
    std::vector<double> zero = p;
    UpdateSModel(zero, chosen, 0.0, lri);
    for (const double beta : tiny_betas) {
      std::vector<double> q = p;
      UpdateSModel(q, chosen, beta, lri);
      for (int j = 0; j < r; ++j)
        ASSERT_EQ(Bits(q[j]), Bits(zero[j])) << "beta " << beta << ", i " << i;
    }
    std::vector<double> above = p;
    UpdateSModel(above, chosen, 0x1p-53, lri);
    lri_differs_at_2_53 += above != zero ? 1 : 0;
    std::vector<double> penalised = p;
    std::vector<double> penalised_zero = p;
    UpdateSModel(penalised, chosen, 1e-300, lrep);
    UpdateSModel(penalised_zero, chosen, 0.0, lrep);
    lrep_differs += penalised != penalised_zero ? 1 : 0;
  }
  EXPECT_GT(lri_differs_at_2_53, 0);
  EXPECT_GT(lrep_differs, 0);
}

// An L_R-I automaton rewarded for one action reaches the fixed point the
// update skips, and stays there; a penalty scheme moves mass at every update
// and is never skipped.
TEST(SModel, AConvergedRewardInactionAutomatonReachesTheFixedPointAndAPenaltySchemeNever) {
  for (int r = 2; r <= 4; ++r) {
    std::vector<double> p(r, 1.0 / r);
    int first_kept = -1;
    for (int step = 0; step < 40'000; ++step) {
      const bool may_change = UpdateSModel(p, r - 1, 0.0, LinearScheme::RewardInaction(0.05));
      if (!may_change && first_kept < 0) first_kept = step;
      if (first_kept >= 0) {
        ASSERT_FALSE(may_change) << "r " << r << " step " << step;
      }
    }
    EXPECT_GT(first_kept, 10'000) << "r "
                                  << r;  // only after the losers have shrunk through the subnormals
    EXPECT_EQ(p[r - 1], 1.0);
    std::vector<double> q(r, 1.0 / r);
    for (int step = 0; step < 40'000; ++step) {
      ASSERT_TRUE(UpdateSModel(q, r - 1, 0.5, LinearScheme::RewardEpsilonPenalty(0.05, 0.01)))
          << step;
    }
  }
}

TEST(Reinforcement, SubnormalNextEntropyGivesTheHardwareSignal) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (const double K : {0.0, 0.5, 1.0, 2.0, 3.0}) {
    const EntropyScale scale(K);
    for (int i = 0; i < 20'000; ++i) {
      ReinforcementInput in;
      in.normalized_reward = unit(rng);
      in.next_entropy = DrawTiny(rng);
      in.next_num_actions = 2 + static_cast<int>(rng() % 5);
      in.K = K;
      const double plain = HardwareQuotient(HardwareProduct(in.normalized_reward, in.next_entropy),
                                            Pow(Log2(static_cast<double>(in.next_num_actions)), K));
      ASSERT_EQ(Bits(Reinforcement(in, scale)), Bits(plain)) << "K " << K << " r " << in.next_num_actions;
      ASSERT_EQ(Bits(Reinforcement(in)), Bits(plain)) << "K " << K << " r " << in.next_num_actions;
    }
  }
}

}  // namespace
}  // namespace lamas
