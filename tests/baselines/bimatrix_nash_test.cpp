#include "common/baselines/bimatrix_nash.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "common/core/counter_rng.hpp"

namespace lamas {
namespace {

constexpr double kGainTolerance = 1e-9;

Eigen::MatrixXd Matrix(int rows, int cols, std::vector<double> values) {
  Eigen::MatrixXd m(rows, cols);
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) m(r, c) = values[r * cols + c];
  }
  return m;
}

Eigen::VectorXd Vec(std::vector<double> values) {
  return Eigen::Map<Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(values.size()));
}

bool Contains(const std::vector<BimatrixEquilibrium>& set, const Eigen::VectorXd& x,
              const Eigen::VectorXd& y) {
  for (const BimatrixEquilibrium& e : set) {
    if ((e.x - x).cwiseAbs().maxCoeff() < 1e-9 && (e.y - y).cwiseAbs().maxCoeff() < 1e-9)
      return true;
  }
  return false;
}

void ExpectAllAreEquilibria(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                            const std::vector<BimatrixEquilibrium>& set) {
  for (const BimatrixEquilibrium& e : set) {
    EXPECT_LE(MaxDeviationGain(A, B, e.x, e.y), kGainTolerance);
    EXPECT_NEAR(e.x.sum(), 1.0, 1e-12);
    EXPECT_NEAR(e.y.sum(), 1.0, 1e-12);
    EXPECT_GE(e.x.minCoeff(), 0.0);
    EXPECT_GE(e.y.minCoeff(), 0.0);
  }
}

TEST(BimatrixNash, MatchingPenniesHasOnlyTheHalfHalfMixedEquilibrium) {
  const Eigen::MatrixXd A = Matrix(2, 2, {1, -1, -1, 1});
  const Eigen::MatrixXd B = -A;
  const auto all = AllEquilibria(A, B);
  ASSERT_EQ(all.size(), 1u);
  EXPECT_TRUE(Contains(all, Vec({0.5, 0.5}), Vec({0.5, 0.5})));
  EXPECT_NEAR(all[0].value1, 0.0, 1e-12);
  for (int label = 0; label < 4; ++label) {
    const BimatrixEquilibrium e = LemkeHowson(A, B, label);
    EXPECT_TRUE(Contains(all, e.x, e.y)) << "label " << label;
  }
}

TEST(BimatrixNash, PrisonersDilemmaHasOnlyDefectDefect) {
  const Eigen::MatrixXd A = Matrix(2, 2, {3, 0, 5, 1});  // actions Cooperate, Defect
  const Eigen::MatrixXd B = A.transpose();
  const auto all = AllEquilibria(A, B);
  ASSERT_EQ(all.size(), 1u);
  EXPECT_TRUE(Contains(all, Vec({0, 1}), Vec({0, 1})));
  EXPECT_DOUBLE_EQ(all[0].value1, 1.0);
  EXPECT_DOUBLE_EQ(all[0].value2, 1.0);
}

TEST(BimatrixNash, BattleOfTheSexesHasTwoPureAndOneMixedEquilibrium) {
  const Eigen::MatrixXd A = Matrix(2, 2, {3, 0, 0, 2});
  const Eigen::MatrixXd B = Matrix(2, 2, {2, 0, 0, 3});
  const auto all = AllEquilibria(A, B);
  ASSERT_EQ(all.size(), 3u);
  EXPECT_TRUE(Contains(all, Vec({1, 0}), Vec({1, 0})));
  EXPECT_TRUE(Contains(all, Vec({0, 1}), Vec({0, 1})));
  EXPECT_TRUE(Contains(all, Vec({0.6, 0.4}), Vec({0.4, 0.6})));
  ExpectAllAreEquilibria(A, B, all);
}

TEST(BimatrixNash, AllEquilibriaStartsWithTheLemkeHowsonResultOfLabelZero) {
  const Eigen::MatrixXd A = Matrix(2, 2, {3, 0, 0, 2});
  const Eigen::MatrixXd B = Matrix(2, 2, {2, 0, 0, 3});
  const auto all = AllEquilibria(A, B);
  const BimatrixEquilibrium first = LemkeHowson(A, B, 0);
  EXPECT_TRUE((all[0].x - first.x).isZero(1e-12) && (all[0].y - first.y).isZero(1e-12));
  // Dropping label 0 brings row action 0 in; column 0 is the best reply to it and
  // row 0 the best reply to that, so the path ends at the pure profile (0, 0).
  EXPECT_TRUE(Contains({all[0]}, Vec({1, 0}), Vec({1, 0})));
}

TEST(BimatrixNash, ThreeActionCoordinationGameHasSevenEquilibria) {
  const Eigen::MatrixXd A = Eigen::MatrixXd::Identity(3, 3);
  const auto all = AllEquilibria(A, A);
  ASSERT_EQ(all.size(), 7u);  // one per non-empty common support
  EXPECT_TRUE(Contains(all, Vec({1, 0, 0}), Vec({1, 0, 0})));
  EXPECT_TRUE(Contains(all, Vec({0.5, 0, 0.5}), Vec({0.5, 0, 0.5})));
  const double third = 1.0 / 3.0;
  EXPECT_TRUE(Contains(all, Vec({third, third, third}), Vec({third, third, third})));
  ExpectAllAreEquilibria(A, A, all);
}

TEST(BimatrixNash, OrderIsDeterministicAndScaleFree) {
  const Eigen::MatrixXd A = Eigen::MatrixXd::Identity(3, 3);
  const auto once = AllEquilibria(A, A);
  const auto scaled = AllEquilibria((7.0 * A.array() - 3.0).matrix(), 0.01 * A);
  ASSERT_EQ(once.size(), scaled.size());
  for (size_t k = 0; k < once.size(); ++k) {
    EXPECT_TRUE((once[k].x - scaled[k].x).isZero(1e-9) && (once[k].y - scaled[k].y).isZero(1e-9));
  }
}

// Hu & Wellman Table 4: the Nash Q-values of GG1 at (0 2); rows agent 1 (Right, Up),
// columns agent 2 (Left, Up). Up weakly dominates for both, so the equilibria are
// {Up} x anything and anything x {Up}; their extreme points are the three pure
// profiles, each worth (97, 97).
TEST(BimatrixNash, GridGameOneStartStateHasThreePureGlobalOptima) {
  const Eigen::MatrixXd Q = Matrix(2, 2, {95.1, 97.0, 97.0, 97.0});
  const auto all = AllEquilibria(Q, Q);
  ASSERT_EQ(all.size(), 3u);
  EXPECT_TRUE(Contains(all, Vec({1, 0}), Vec({0, 1})));  // (Right, Up)
  EXPECT_TRUE(Contains(all, Vec({0, 1}), Vec({1, 0})));  // (Up, Left)
  EXPECT_TRUE(Contains(all, Vec({0, 1}), Vec({0, 1})));  // (Up, Up)
  for (const BimatrixEquilibrium& e : all) {
    EXPECT_NEAR(e.value1, 97.0, 1e-9);
    EXPECT_NEAR(e.value2, 97.0, 1e-9);
  }
}

TEST(BimatrixNash, AllZeroGameGivesEveryPureProfileWithoutCycling) {
  const Eigen::MatrixXd Z = Eigen::MatrixXd::Zero(3, 4);
  const auto all = AllEquilibria(Z, Z);
  EXPECT_EQ(all.size(), 12u);  // the extreme points of the whole strategy space
  ExpectAllAreEquilibria(Z, Z, all);
}

// Degenerate: the row player is indifferent everywhere, the column player
// coordinates. Equilibria: x0 >= 1/2 with column 0, x0 <= 1/2 with column 1, and
// x0 = 1/2 with any y. The extreme points include (1/2, 1/2) against a pure
// column: supports of different sizes, which plain support enumeration misses.
TEST(BimatrixNash, DegenerateGameGivesExtremeEquilibriaWithUnequalSupports) {
  const Eigen::MatrixXd A = Eigen::MatrixXd::Ones(2, 2);
  const Eigen::MatrixXd B = Eigen::MatrixXd::Identity(2, 2);
  const auto all = SupportEnumeration(A, B);
  ASSERT_EQ(all.size(), 4u);
  EXPECT_TRUE(Contains(all, Vec({1, 0}), Vec({1, 0})));
  EXPECT_TRUE(Contains(all, Vec({0.5, 0.5}), Vec({1, 0})));
  EXPECT_TRUE(Contains(all, Vec({0.5, 0.5}), Vec({0, 1})));
  EXPECT_TRUE(Contains(all, Vec({0, 1}), Vec({0, 1})));
  ExpectAllAreEquilibria(A, B, AllEquilibria(A, B));
}

TEST(BimatrixNash, OneRowGameIsTheColumnPlayersBestResponse) {
  const Eigen::MatrixXd A = Matrix(1, 3, {0, 0, 0});
  const Eigen::MatrixXd B = Matrix(1, 3, {1, 4, 2});
  const auto all = AllEquilibria(A, B);
  ASSERT_EQ(all.size(), 1u);
  EXPECT_TRUE(Contains(all, Vec({1}), Vec({0, 1, 0})));
}

Eigen::MatrixXd RandomMatrix(const CounterRng& rng, int rows, int cols, int game, int player,
                             int levels) {
  Eigen::MatrixXd m(rows, cols);
  for (int k = 0; k < rows * cols; ++k) {
    const double u = rng.uniform(game, Stream::kBaseline, k, player);
    m(k / cols, k % cols) = levels > 0 ? static_cast<double>(static_cast<int>(u * levels)) : u;
  }
  return m;
}

// Cross-check on 3x3 and 4x4 games, continuous payoffs (nondegenerate with
// probability 1, so the equilibrium count is odd) and payoffs in {0, 1, 2}
// (degenerate ties): every Lemke-Howson result is one of the enumerated extreme
// equilibria, no returned profile admits a gainful pure deviation, and the lazy
// EquilibriumAt agrees with the full AllEquilibria order.
TEST(BimatrixNash, LemkeHowsonResultsAppearInTheEnumerationOfRandomGames) {
  const CounterRng rng(2024, 0);
  int game = 0;
  for (int size : {3, 4}) {
    for (int levels : {0, 3}) {
      for (int k = 0; k < 100; ++k, ++game) {
        const Eigen::MatrixXd A = RandomMatrix(rng, size, size, game, 0, levels);
        const Eigen::MatrixXd B = RandomMatrix(rng, size, size, game, 1, levels);
        const auto enumerated = SupportEnumeration(A, B);
        ASSERT_FALSE(enumerated.empty());
        ExpectAllAreEquilibria(A, B, enumerated);
        if (levels == 0) {
          EXPECT_EQ(enumerated.size() % 2, 1u) << "game " << game;
        }
        for (int label = 0; label < 2 * size; ++label) {
          const BimatrixEquilibrium e = LemkeHowson(A, B, label);
          EXPECT_LE(MaxDeviationGain(A, B, e.x, e.y), kGainTolerance);
          EXPECT_TRUE(Contains(enumerated, e.x, e.y)) << "game " << game << " label " << label;
        }
        const auto all = AllEquilibria(A, B);
        EXPECT_EQ(all.size(), enumerated.size()) << "game " << game;
        for (std::size_t index = 0; index < 3; ++index) {
          const BimatrixEquilibrium e = EquilibriumAt(A, B, index);
          const BimatrixEquilibrium& want = all[std::min(index, all.size() - 1)];
          EXPECT_TRUE((e.x - want.x).isZero(1e-12) && (e.y - want.y).isZero(1e-12))
              << "game " << game << " index " << index;
        }
      }
    }
  }
}

}  // namespace
}  // namespace lamas
