#include "common/experiments/reproduce/stats.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "common/core/error.hpp"

namespace lamas {
namespace {

TEST(ReproduceStats, MeanCiIsMeanPlusMinusTwoStandardErrors) {
  // sd of {1, 2, 3, 4} is sqrt(5/3); se = sd / 2.
  const MeanCi m = MeanWithCi({1, 2, 3, 4});
  EXPECT_DOUBLE_EQ(m.mean, 2.5);
  EXPECT_NEAR(m.hi - m.mean, kZ95 * std::sqrt(5.0 / 3.0) / 2.0, 1e-12);
  EXPECT_NEAR(m.mean - m.lo, m.hi - m.mean, 1e-12);
  EXPECT_EQ(m.n, 4);
}

TEST(ReproduceStats, PercentilesInterpolateLikeNumpy) {
  EXPECT_DOUBLE_EQ(Percentile({10, 1, 5}, 0.5), 5.0);
  EXPECT_DOUBLE_EQ(Percentile({1, 2, 3, 4}, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(Percentile({1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11}, 0.1), 2.0);
  EXPECT_THROW(Percentile({}, 0.5), ContractViolation);
}

TEST(ReproduceStats, WilsonIntervalOfZeroAndAllSuccessesStaysInsideZeroOne) {
  const MeanCi none = WilsonInterval(0, 20);
  EXPECT_DOUBLE_EQ(none.lo, 0.0);
  EXPECT_NEAR(none.hi, 0.161, 1e-3);  // the textbook value for 0/20
  const MeanCi all = WilsonInterval(20, 20);
  EXPECT_NEAR(all.lo, 0.839, 1e-3);
  EXPECT_DOUBLE_EQ(all.hi, 1.0);
}

TEST(ReproduceStats, ADifferenceCountsOnlyBeyondTwoStandardErrors) {
  EXPECT_EQ(CompareMeans({10, 11, 12, 10, 11}, {1, 2, 1, 2, 1}).sign, 1);
  EXPECT_EQ(CompareMeans({1, 2, 1, 2, 1}, {10, 11, 12, 10, 11}).sign, -1);
  EXPECT_EQ(CompareMeans({1, 5, 1, 5}, {2, 4, 2, 4}).sign, 0);
  // Constant samples: an exact gap is significant, no gap is not.
  EXPECT_EQ(CompareMeans({3, 3}, {2, 2}).sign, 1);
  EXPECT_EQ(CompareMeans({3, 3}, {3, 3}).sign, 0);
}

TEST(ReproduceStats, RatesCompareAsTwoProportions) {
  EXPECT_EQ(CompareRates(20, 20, 0, 20).sign, 1);
  EXPECT_EQ(CompareRates(0, 20, 0, 20).sign, 0);
  EXPECT_EQ(CompareRates(18, 20, 20, 20).sign, 0);  // 10 points on 20 runs: within noise
  EXPECT_EQ(CompareRates(40, 200, 100, 200).sign, -1);
}

TEST(ReproduceStats, CorrelationOfOpposedSeriesIsMinusOne) {
  EXPECT_NEAR(Correlation({1, 2, 3}, {6, 4, 2}), -1.0, 1e-12);
  EXPECT_DOUBLE_EQ(Correlation({1, 1, 1}, {1, 2, 3}), 0.0);
}

}  // namespace
}  // namespace lamas
