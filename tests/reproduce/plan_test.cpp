#include "common/experiments/reproduce/plan.hpp"

#include <gtest/gtest.h>

#include "common/core/error.hpp"
#include "common/experiments/reproduce/claims.hpp"
#include "common/experiments/reproduce/executor.hpp"
#include "common/experiments/reproduce/presentation.hpp"
#include "common/games/grid_games.hpp"

namespace lamas {
namespace {

std::vector<std::string> Keys(int experiment, const GamePtr& game, const Scale& scale) {
  std::vector<std::string> keys;
  for (const Series& s : ExperimentSeries(FindExperiment(experiment), *game, scale)) {
    keys.push_back(SpecKey(game->name(), s.spec));
  }
  return keys;
}

TEST(ReproducePlan, ExperimentsThreeAndFiveShareTheirRuns) {
  const Scale paper = ScaleByName("paper");
  EXPECT_EQ(Keys(3, MakeGG1(), paper), Keys(5, MakeGG1(), paper));
  EXPECT_EQ(Keys(4, MakeGG2(), paper), Keys(6, MakeGG2(), paper));
}

TEST(ReproducePlan, ThePaperConfigurationServesExperimentsOneThreeFourSevenNineAndTen) {
  const Scale paper = ScaleByName("paper");
  const GamePtr gg1 = MakeGG1();
  const std::string proposed = SpecKey("gg1", LearnerSpec{"proposed", "", PaperProposedConfig(paper)});
  EXPECT_EQ(Keys(1, gg1, paper)[3], proposed);
  EXPECT_EQ(Keys(3, gg1, paper)[2], proposed);  // a = 0.05
  EXPECT_EQ(Keys(4, gg1, paper)[0], proposed);  // K = 1
  EXPECT_EQ(Keys(7, gg1, paper)[0], proposed);
  EXPECT_EQ(Keys(8, gg1, paper)[0], proposed);
  EXPECT_EQ(Keys(9, gg1, paper)[0], proposed);  // K = 1 fixed
  EXPECT_EQ(Keys(10, gg1, paper)[0], proposed);
  // Experiment 2's "maximum dummies" is Experiment 3's a = 0.01 curve.
  EXPECT_EQ(Keys(2, gg1, paper)[0], Keys(3, gg1, paper)[1]);
}

TEST(ReproducePlan, DummyCountsAreTheMaximumAQuarterAnEighthAndZero) {
  const Scale quick = ScaleByName("quick");
  std::vector<int> gg1, gg2;
  for (const Series& s : ExperimentSeries(FindExperiment(2), *MakeGG1(), quick)) gg1.push_back(s.spec.config.dummy_states);
  for (const Series& s : ExperimentSeries(FindExperiment(2), *MakeGG2(), quick)) gg2.push_back(s.spec.config.dummy_states);
  EXPECT_EQ(gg1, (std::vector<int>{-1, 14, 7, 0}));  // m = 57 states; -1 is the maximum, 56
  EXPECT_EQ(gg2, (std::vector<int>{-1, 13, 6, 0}));  // m = 56; -1 is 55
}

TEST(ReproducePlan, ExperimentTenIsFigureSeventeenOnGG1AndEighteenOnGG2) {
  EXPECT_EQ(FigureOf(FindExperiment(1), "gg1"), "8");
  EXPECT_EQ(FigureOf(FindExperiment(9), "gg2"), "16");
  EXPECT_EQ(FigureOf(FindExperiment(10), "gg1"), "17");
  EXPECT_EQ(FigureOf(FindExperiment(10), "gg2"), "18");
}

TEST(ReproducePlan, OfflineRowsUseHuAndWellmansProtocol) {
  const Scale paper = ScaleByName("paper");
  const TableRow& nash_single = OfflineTables()[0].rows[1];
  const LearnerSpec q = TableSpec(nash_single, paper);
  EXPECT_EQ(q.algorithm, "nash-q-first");
  EXPECT_EQ(q.agent2, "single-q");
  EXPECT_EQ(q.config.episodes, 5000);
  EXPECT_TRUE(q.config.explore_uniform);
  EXPECT_LE(q.config.alpha, 0.0);
  EXPECT_EQ(q.config.start, StartMode::kRandom);
  const LearnerSpec la = TableSpec(OfflineTables()[0].rows[3], paper, /*lrep=*/true);
  EXPECT_EQ(la.algorithm, "proposed");
  EXPECT_DOUBLE_EQ(la.config.b, la.config.a / 10.0);
  EXPECT_EQ(la.config.start, StartMode::kRandom);
}

TEST(ReproducePlan, BadSelectionsAndScalesAreUsageErrors) {
  EXPECT_THROW(ParseSelection("11"), UsageError);
  EXPECT_THROW(ParseSelection("table3"), UsageError);
  EXPECT_THROW(ScaleByName("huge"), UsageError);
  EXPECT_EQ(ParseSelection("all").experiments.size(), 10u);
  EXPECT_EQ(ParseSelection("table2").tables, (std::vector<int>{2}));
}

// A curve whose runs all have the given late reward and Nash verdict.
CurveResult Synthetic(std::vector<double> late, std::vector<bool> nash) {
  CurveResult c;
  for (std::size_t i = 0; i < late.size(); ++i) {
    RunRecord r;
    r.late_reward = late[i];
    r.nash_path = nash[i];
    c.runs.push_back(r);
  }
  return c;
}

TEST(ReproducePresentation, GG1sPossibleRangesFollowFromItsRewardsStepCapAndActionCounts) {
  const GamePtr gg1 = MakeGG1();
  // An episode of at most 100 steps: -1 per collision at worst, the goal's 100 at best.
  EXPECT_EQ(PossibleRange(Metric::kReward1, *gg1, 100).lo, -100.0);
  EXPECT_EQ(PossibleRange(Metric::kReward1, *gg1, 100).hi, 100.0);
  EXPECT_EQ(PossibleRange(Metric::kCollisions, *gg1, 40).hi, 40.0);
  // Agent 1 has 2 legal moves at (0 2) (Up, Right): 1 bit; 4 somewhere else: 2 bits.
  EXPECT_EQ(PossibleRange(Metric::kStartEntropy, *gg1, 100).hi, 1.0);
  EXPECT_EQ(PossibleRange(Metric::kGeneralEntropy, *gg1, 100).hi, 2.0);
  EXPECT_EQ(PossibleRange(Metric::kNashRate, *gg1, 100).hi, 1.0);
}

TEST(ReproduceClaims, BeatingNeedsBothMetricsForHoldsAndOneForPartly) {
  const CurveResult good = Synthetic({100, 99, 100, 98}, {true, true, true, true});
  const CurveResult poor = Synthetic({50, 52, 49, 51}, {false, false, false, false});
  const CurveResult rich_but_off = Synthetic({100, 99, 100, 98}, {false, false, false, false});
  EXPECT_EQ(Beats(good, poor).verdict, Verdict::kHolds);
  EXPECT_EQ(Beats(rich_but_off, poor).verdict, Verdict::kPartly);
  EXPECT_EQ(Beats(poor, good).verdict, Verdict::kDoesNotHold);
  EXPECT_EQ(Beats(good, good).verdict, Verdict::kDoesNotHold);
}

TEST(ReproduceClaims, AnExperimentHoldsOnlyWhenEveryCheckHolds) {
  EXPECT_EQ(Combine({Verdict::kHolds, Verdict::kHolds}), Verdict::kHolds);
  EXPECT_EQ(Combine({Verdict::kHolds, Verdict::kDoesNotHold}), Verdict::kPartly);
  EXPECT_EQ(Combine({Verdict::kDoesNotHold, Verdict::kDoesNotHold}), Verdict::kDoesNotHold);
}

}  // namespace
}  // namespace lamas
