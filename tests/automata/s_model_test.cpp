#include "common/automata/s_model.hpp"

#include <gtest/gtest.h>

#include <array>
#include <bit>
#include <cstdint>
#include <numeric>
#include <vector>

#include "common/automata/entropy.hpp"
#include "common/core/counter_rng.hpp"
#include "common/core/error.hpp"

namespace lamas {
namespace {

constexpr double kExact = 1e-15;

// Hand computation, r = 3, chosen = 0, a = 0.1, beta = 0.25, L_R-I:
// p0 = 0.5 + 0.1*0.75*0.5 = 0.5375; p1 = 0.3 - 0.075*0.3 = 0.2775; p2 = 0.2 - 0.075*0.2 = 0.185.
TEST(SModel, RewardInactionStepMatchesHandComputation) {
  std::vector<double> p = {0.5, 0.3, 0.2};
  UpdateSModel(p, 0, 0.25, LinearScheme::RewardInaction(0.1));
  EXPECT_NEAR(p[0], 0.5375, kExact);
  EXPECT_NEAR(p[1], 0.2775, kExact);
  EXPECT_NEAR(p[2], 0.185, kExact);
}

// L_R-P, r = 3, chosen = 1, a = b = 0.1, beta = 0.5: reward term 0.05, penalty 0.05.
// p1 = 0.3 + 0.05*0.7 - 0.05*0.3 = 0.32
// p0 = 0.5 - 0.05*0.5 + 0.05*(0.5 - 0.5) = 0.475
// p2 = 0.2 - 0.05*0.2 + 0.05*(0.5 - 0.2) = 0.205
TEST(SModel, RewardPenaltyStepMatchesHandComputation) {
  std::vector<double> p = {0.5, 0.3, 0.2};
  UpdateSModel(p, 1, 0.5, LinearScheme::RewardPenalty(0.1));
  EXPECT_NEAR(p[0], 0.475, kExact);
  EXPECT_NEAR(p[1], 0.32, kExact);
  EXPECT_NEAR(p[2], 0.205, kExact);
}

// L_R-eP with epsilon 0.1 and a = 0.2: b = 0.02. r = 2, chosen 0, beta = 1 (pure penalty):
// p0 = 0.6 - 0.02*0.6 = 0.588; p1 = 0.4 + 0.02*(1 - 0.4) = 0.412.
TEST(SModel, EpsilonPenaltyFullPenaltyMovesMassToTheOtherAction) {
  std::vector<double> p = {0.6, 0.4};
  UpdateSModel(p, 0, 1.0, LinearScheme::RewardEpsilonPenalty(0.2, 0.1));
  EXPECT_NEAR(p[0], 0.588, kExact);
  EXPECT_NEAR(p[1], 0.412, kExact);
}

TEST(SModel, RewardInactionIgnoresFullPenalty) {
  std::vector<double> p = {0.6, 0.4};
  UpdateSModel(p, 0, 1.0, LinearScheme::RewardInaction(0.2));
  EXPECT_DOUBLE_EQ(p[0], 0.6);
  EXPECT_DOUBLE_EQ(p[1], 0.4);
}

TEST(SModel, FullRewardWithAOneMakesTheActionCertain) {
  std::vector<double> p = {0.25, 0.25, 0.25, 0.25};
  UpdateSModel(p, 2, 0.0, LinearScheme::RewardInaction(1.0));
  EXPECT_EQ(p, (std::vector<double>{0.0, 0.0, 1.0, 0.0}));
}

TEST(SModel, VectorStaysAProbabilityVectorOverManyUpdates) {
  std::vector<double> p = {0.25, 0.25, 0.25, 0.25};
  const LinearScheme scheme{0.3, 0.05};
  for (int t = 0; t < 100000; ++t) {
    UpdateSModel(p, t % 4 == 3 ? 3 : t % 3, (t % 7) / 6.0, scheme);
    double sum = 0.0;
    for (double q : p) {
      ASSERT_GE(q, 0.0);
      ASSERT_LE(q, 1.0);
      sum += q;
    }
    ASSERT_NEAR(sum, 1.0, 1e-12);
  }
}

TEST(SModel, SchemesAreNamedByTheirPenalty) {
  EXPECT_EQ(LinearScheme::RewardInaction(0.05).name(), "L_R-I");
  EXPECT_EQ(LinearScheme::RewardPenalty(0.05).name(), "L_R-P");
  EXPECT_EQ(LinearScheme::RewardEpsilonPenalty(0.05, 0.1).name(), "L_R-eP");
}

TEST(SModel, OutOfRangeParametersAreUsageErrors) {
  EXPECT_THROW(ValidateScheme({0.0, 0.0}), UsageError);
  EXPECT_THROW(ValidateScheme({1.5, 0.0}), UsageError);
  EXPECT_THROW(ValidateScheme({0.1, -0.1}), UsageError);
  EXPECT_NO_THROW(ValidateScheme({1.0, 1.0}));
}

TEST(SModel, SelectActionWalksTheCumulativeDistribution) {
  const std::vector<double> p = {0.2, 0.5, 0.3};
  EXPECT_EQ(SelectAction(p, 0.0), 0);
  EXPECT_EQ(SelectAction(p, 0.1999), 0);
  EXPECT_EQ(SelectAction(p, 0.2), 1);
  EXPECT_EQ(SelectAction(p, 0.69), 1);
  EXPECT_EQ(SelectAction(p, 0.7), 2);
  EXPECT_EQ(SelectAction(p, 0.9999999), 2);
}

TEST(SModel, GreedyActionBreaksTiesToTheLowestIndex) {
  EXPECT_EQ(GreedyAction(std::vector<double>{0.4, 0.4, 0.2}), 0);
  EXPECT_EQ(GreedyAction(std::vector<double>{0.2, 0.4, 0.4}), 1);
  EXPECT_EQ(GreedyAction(std::vector<double>{0.1, 0.2, 0.7}), 2);
}

// Eq. (7) exactly as written, penalty terms included: the reference for the
// L_R-I branch of UpdateSModel, which leaves them out.
void GeneralUpdate(std::vector<double>& p, int chosen, double beta, const LinearScheme& scheme) {
  const int r = static_cast<int>(p.size());
  const double reward = scheme.a * (1.0 - beta);
  const double penalty = scheme.b * beta;
  const double spread = penalty / (r - 1);
  double sum = 0.0;
  for (int j = 0; j < r; ++j) {
    double q = p[j];
    q += j == chosen ? reward * (1.0 - q) - penalty * q : -reward * q + spread - penalty * q;
    q = q < 0.0 ? 0.0 : (q > 1.0 ? 1.0 : q);
    p[j] = q;
    sum += q;
  }
  for (double& q : p) q *= 1.0 / sum;
}

TEST(SModel, RewardInactionBranchIsBitIdenticalToTheGeneralUpdate) {
  const CounterRng rng(5, 0);
  const double edges[] = {0.0, 1.0, 0x1p-1074, 0x1p-1022, 1e-300, 0.5, 1.0 - 0x1p-53};
  for (int t = 0; t < 20000; ++t) {
    const int r = 2 + t % 5;
    std::vector<double> p(r);
    double sum = 0.0;
    for (int j = 0; j < r; ++j) {
      const double u = rng.uniform(t, Stream::kBaseline, j, 0);
      p[j] = t % 3 == 0 ? edges[(t + j) % 7] : u;
      sum += p[j];
    }
    if (sum == 0.0) p[0] = sum = 1.0;
    for (double& q : p) q /= sum;
    const double beta = t % 4 == 0 ? (t % 8 == 0 ? 0.0 : 1.0) : rng.uniform(t, Stream::kBaseline, -1, 1);
    const LinearScheme lri = LinearScheme::RewardInaction(t % 2 == 0 ? 0.05 : 1.0);
    std::vector<double> fast = p;
    std::vector<double> general = p;
    UpdateSModel(fast, t % r, beta, lri);
    GeneralUpdate(general, t % r, beta, lri);
    for (int j = 0; j < r; ++j) {
      ASSERT_EQ(std::bit_cast<std::uint64_t>(fast[j]), std::bit_cast<std::uint64_t>(general[j]))
          << "update " << t << " action " << j;
    }
  }
}

// The two-, three- and four-action copies (in registers) against the run-time-size loop, for every scheme
// (L_R-I, L_R-eP, L_R-P) and for the entropy: the same bits.
TEST(SModel, FixedSizeUpdatesAndEntropyAreBitIdenticalToTheRunTimeSizeLoops) {
  const CounterRng rng(6, 0);
  const double edges[] = {0.0, 1.0, 0x1p-1074, 0x1p-1022, 1e-300, 0.5, 1.0 - 0x1p-53};
  const LinearScheme schemes[] = {LinearScheme::RewardInaction(0.05), LinearScheme::RewardEpsilonPenalty(0.05, 0.1),
                                  LinearScheme::RewardPenalty(0.05), LinearScheme::RewardInaction(1.0)};
  for (int t = 0; t < 20000; ++t) {
    std::array<double, 4> p{};
    double sum = 0.0;
    for (int j = 0; j < 4; ++j) {
      p[j] = t % 3 == 0 ? edges[(t + j) % 7] : rng.uniform(t, Stream::kBaseline, j, 0);
      sum += p[j];
    }
    if (sum == 0.0) p[0] = sum = 1.0;
    for (double& q : p) q /= sum;
    const double beta = t % 4 == 0 ? (t % 8 == 0 ? 0.0 : 1.0) : rng.uniform(t, Stream::kBaseline, -1, 1);
    std::array<double, 4> unrolled = p;
    std::array<double, 4> loop = p;
    internal::UpdateSModelOn<4>(unrolled.data(), 4, t % 4, beta, schemes[t % 4]);
    std::array<double, 3> three{p[0], p[1], 1.0 - p[0] - p[1] < 0.0 ? 0.0 : 1.0 - p[0] - p[1]};
    std::array<double, 3> three_loop = three;
    internal::UpdateSModelOn<3>(three.data(), 3, t % 3, beta, schemes[t % 4]);
    internal::UpdateSModelOn<0>(three_loop.data(), 3, t % 3, beta, schemes[t % 4]);
    std::array<double, 2> two{p[0], 1.0 - p[0]};
    std::array<double, 2> two_loop = two;
    internal::UpdateSModelOn<2>(two.data(), 2, t % 2, beta, schemes[t % 4]);
    internal::UpdateSModelOn<0>(two_loop.data(), 2, t % 2, beta, schemes[t % 4]);
    ASSERT_EQ(three, three_loop) << "update " << t;
    ASSERT_EQ(two, two_loop) << "update " << t;
    internal::UpdateSModelOn<0>(loop.data(), 4, t % 4, beta, schemes[t % 4]);
    for (int j = 0; j < 4; ++j) {
      ASSERT_EQ(std::bit_cast<std::uint64_t>(unrolled[j]), std::bit_cast<std::uint64_t>(loop[j]))
          << "update " << t << " action " << j;
    }
    ASSERT_EQ(std::bit_cast<std::uint64_t>(internal::EntropyBitsOf(p.data(), std::integral_constant<int, 4>{})),
              std::bit_cast<std::uint64_t>(internal::EntropyBitsOf(p.data(), 4)))
        << "entropy " << t;
  }
}

}  // namespace
}  // namespace lamas
