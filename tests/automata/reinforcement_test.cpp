#include "common/automata/reinforcement.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <vector>

#include "common/automata/entropy.hpp"

namespace lamas {
namespace {

TEST(Entropy, UniformVectorHasLog2REntropyAndUnitVectorZero) {
  EXPECT_DOUBLE_EQ(EntropyBits(std::vector<double>{0.25, 0.25, 0.25, 0.25}), 2.0);
  EXPECT_DOUBLE_EQ(EntropyBits(std::vector<double>{0.5, 0.5}), 1.0);
  EXPECT_DOUBLE_EQ(EntropyBits(std::vector<double>{0.0, 1.0, 0.0}), 0.0);
  EXPECT_EQ(MaxEntropyBits(3), Log2(3.0));
  EXPECT_DOUBLE_EQ(MaxEntropyBits(3), 1.584962500721156);
}

TEST(Entropy, MatchesHandComputation) {
  // -(0.5 log2 0.5 + 0.25 log2 0.25 * 2) = 0.5 + 1 = 1.5 bits.
  EXPECT_DOUBLE_EQ(EntropyBits(std::vector<double>{0.5, 0.25, 0.25}), 1.5);
}

TEST(NormalizeReward, BestRewardMapsToZeroAndWorstToOne) {
  const RewardBounds grid{-1.0, 100.0};
  EXPECT_DOUBLE_EQ(NormalizeReward(100.0, grid), 0.0);
  EXPECT_DOUBLE_EQ(NormalizeReward(-1.0, grid), 1.0);
  EXPECT_DOUBLE_EQ(NormalizeReward(0.0, grid), 100.0 / 101.0);
}

ReinforcementInput Base() {
  ReinforcementInput in;
  in.normalized_reward = 100.0 / 101.0;
  in.next_entropy = 1.5;
  in.next_num_actions = 4;
  in.K = 1.0;
  return in;
}

TEST(Reinforcement, ReachingTheOwnGoalIsFullReward) {
  ReinforcementInput in = Base();
  in.reached_own_goal = true;
  EXPECT_EQ(Reinforcement(in), 0.0);
  in.use_entropy = false;
  EXPECT_EQ(Reinforcement(in), 0.0);
}

TEST(Reinforcement, TerminalByAnotherAgentGivesTheNormalizedReward) {
  ReinforcementInput in = Base();
  in.next_terminal = true;
  EXPECT_DOUBLE_EQ(Reinforcement(in), 100.0 / 101.0);
}

TEST(Reinforcement, EntropyTermScalesByHOverHmaxToTheK) {
  ReinforcementInput in = Base();  // H = 1.5 of Hmax = 2
  EXPECT_DOUBLE_EQ(Reinforcement(in), (100.0 / 101.0) * 1.5 / 2.0);
  in.K = 3.0;
  EXPECT_DOUBLE_EQ(Reinforcement(in), (100.0 / 101.0) * 1.5 / 8.0);
  in.K = 0.0;  // Hmax^0 = 1: beta = rn * 1.5, clamped to 1
  EXPECT_DOUBLE_EQ(Reinforcement(in), 1.0);
}

TEST(Reinforcement, CertainNextStateIsFullReward) {
  ReinforcementInput in = Base();
  in.next_entropy = 0.0;
  EXPECT_EQ(Reinforcement(in), 0.0);
}

TEST(Reinforcement, SingleActionNextStateHasNoEntropyTerm) {
  ReinforcementInput in = Base();
  in.next_num_actions = 1;
  in.next_entropy = 0.0;
  EXPECT_EQ(Reinforcement(in), 0.0);
}

TEST(Reinforcement, WithoutEntropyTheSignalIsTheNormalizedReward) {
  ReinforcementInput in = Base();
  in.use_entropy = false;
  EXPECT_DOUBLE_EQ(Reinforcement(in), 100.0 / 101.0);
  in.normalized_reward = 1.0;  // a collision
  EXPECT_DOUBLE_EQ(Reinforcement(in), 1.0);
}

TEST(EntropyScale, CachedSignalIsBitIdenticalToOnePowPerSignal) {
  for (double K : {0.0, 0.5, 1.0, 1.5, 2.0, 3.0, 2.37}) {
    const EntropyScale scale(K);
    for (int r = 0; r <= EntropyScale::kCachedActions + 4; ++r) {
      ReinforcementInput in = Base();
      in.K = K;
      in.next_num_actions = r;
      in.next_entropy = r > 1 ? 0.7 * MaxEntropyBits(r) : 0.0;
      ASSERT_EQ(Reinforcement(in, scale), Reinforcement(in)) << "K " << K << " r " << r;
      if (r > 1) {
        ASSERT_EQ(scale.of(r), Pow(MaxEntropyBits(r), K));
      }
    }
  }
}

// The exact reciprocals (power-of-two denominators: r = 2, and r = 4 at integer
// K) against the division, over many numerators including subnormal ones.
TEST(EntropyScale, DivisionByAnExactReciprocalIsBitIdenticalToTheDivision) {
  const double numerators[] = {0.0, 0x1p-1074, 0x1p-1060, 0x1p-1022, 1e-300, 1e-17, 0.1, 1.0 / 3.0,
                               0.5, 100.0 / 101.0, 1.0, 1.0 - 0x1p-53, 1.9999999999999998, 2.0};
  for (double K : {0.0, 0.5, 1.0, 1.5, 2.0, 3.0, 2.37, 10.0}) {
    const EntropyScale scale(K);
    for (int r = 2; r <= EntropyScale::kCachedActions + 4; ++r) {
      for (double x : numerators) {
        for (int k = 0; k < 200; ++k) {
          const double y = x * (1.0 + k * 0x1p-40);
          ASSERT_EQ(std::bit_cast<std::uint64_t>(scale.divide(y, r)),
                    std::bit_cast<std::uint64_t>(y / Pow(MaxEntropyBits(r), K)))
              << "K " << K << " r " << r << " x " << y;
        }
      }
    }
  }
}

TEST(EntropyScale, SetKRecomputesTheDenominators) {
  EntropyScale scale(1.0);
  EXPECT_EQ(scale.of(4), 2.0);
  scale.set_K(2.0);
  EXPECT_EQ(scale.K(), 2.0);
  EXPECT_EQ(scale.of(4), 4.0);
}

}  // namespace
}  // namespace lamas
