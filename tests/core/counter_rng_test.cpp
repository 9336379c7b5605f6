#include "common/core/counter_rng.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace lamas {
namespace {

TEST(CounterRng, SameKeyGivesSameDrawWhateverTheOrder) {
  CounterRng a(7, 3);
  CounterRng b(7, 3);
  const double late = b.uniform(1000, Stream::kTransition, 12, 1);
  const double early = a.uniform(1000, Stream::kTransition, 12, 1);
  EXPECT_EQ(early, late);
}

TEST(CounterRng, EveryKeyComponentChangesTheDraw) {
  const CounterRng base(7, 3);
  const auto ref = base.bits(10, Stream::kActionSelection, 5, 0);
  EXPECT_NE(ref, CounterRng(8, 3).bits(10, Stream::kActionSelection, 5, 0));
  EXPECT_NE(ref, CounterRng(7, 4).bits(10, Stream::kActionSelection, 5, 0));
  EXPECT_NE(ref, base.bits(11, Stream::kActionSelection, 5, 0));
  EXPECT_NE(ref, base.bits(10, Stream::kTransition, 5, 0));
  EXPECT_NE(ref, base.bits(10, Stream::kActionSelection, 6, 0));
  EXPECT_NE(ref, base.bits(10, Stream::kActionSelection, 5, 1));
}

// Statistical: 200,000 draws into 10 bins; a chi-squared statistic above 33.7
// (p = 0.0001 at 9 degrees of freedom) would mean a visibly non-uniform mixer.
TEST(CounterRng, UniformDrawsPassChiSquaredAtFixedSeed) {
  const CounterRng rng(1, 0);
  std::vector<int> bins(10, 0);
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double u = rng.uniform(i, Stream::kActionSelection, i % 57, i % 2);
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    ++bins[static_cast<int>(u * 10)];
  }
  double chi2 = 0.0;
  for (int count : bins) chi2 += std::pow(count - n / 10.0, 2) / (n / 10.0);
  EXPECT_LT(chi2, 33.7);
}

TEST(CounterRng, BelowStaysInRange) {
  const CounterRng rng(1, 0);
  for (int i = 0; i < 10000; ++i) EXPECT_LT(rng.below(3, i, Stream::kDummyPlacement, 0, 0), 3u);
}

TEST(CounterRng, DrawKeyGivesTheSameBitsAsTheFullKeyForEveryState) {
  const CounterRng rng(11, 3);
  for (std::uint64_t step : {0ull, 1ull, 77ull, 123456789ull}) {
    for (int agent = -1; agent < 4; ++agent) {
      const DrawKey key = rng.key(step, Stream::kActionSelection, agent);
      for (std::int64_t state = -1; state < 70; ++state) {
        ASSERT_EQ(key.bits(state), rng.bits(step, Stream::kActionSelection, state, agent));
        ASSERT_EQ(key.uniform(state), rng.uniform(step, Stream::kActionSelection, state, agent));
      }
    }
  }
}

}  // namespace
}  // namespace lamas
