// The seed paper's qualitative claims at quick scale (20 runs of 1000 episodes per
// curve, 20 offline trials of 2000 episodes, seed 1; the plan's own quick setting,
// so these are the numbers `lamas reproduce --scale quick` reports). Results are
// deterministic at a fixed seed, so each threshold is a statement about this
// implementation, chosen with a margin against what was measured (stated per
// test); a claim that does not hold is asserted as it is and named so.
//
// "A beats B" uses the report's metrics (claims.hpp): late reward (agent 1's mean
// reward over the last 20% of episodes) and the Nash-path rate of the final
// greedy policy, each significant only beyond 1.96 standard errors.
#include <gtest/gtest.h>

#include <thread>

#include "common/experiments/reproduce/claims.hpp"
#include "common/experiments/reproduce/plan.hpp"
#include "common/games/grid_games.hpp"

namespace lamas {
namespace {

constexpr std::uint64_t kSeed = 1;

int Threads() { return std::max(1, static_cast<int>(std::thread::hardware_concurrency())); }

CurveResult RunSpec(const GamePtr& game, const LearnerSpec& spec, int runs, bool track) {
  return RunCurve(CurveJob{game, spec, kSeed, runs, track}, Threads());
}

// Curve `index` of an online experiment at quick scale.
CurveResult Online(int experiment, const GamePtr& game, std::size_t index) {
  const Scale quick = ScaleByName("quick");
  const std::vector<Series> series = ExperimentSeries(FindExperiment(experiment), *game, quick);
  return RunSpec(game, series.at(index).spec, quick.online_runs, /*track=*/true);
}

enum Ablation { kBasic = 0, kStigmergy = 1, kEntropy = 2, kProposed = 3 };

// Measured: GG1 late reward 80.2 vs 23.4 and Nash path 18/20 vs 12/20; GG2 65.0
// vs 37.9 and 20/20 vs 14/20 (the GG2 reward gap is within noise: entropy-only
// runs either lock into collisions or reach the goal).
TEST(QuickClaims, ProposedBeatsEntropyOnly) {
  for (const GamePtr& game : {MakeGG1(), MakeGG2()}) {
    const BeatResult r = Beats(Online(1, game, kProposed), Online(1, game, kEntropy));
    EXPECT_EQ(r.nash_rate.sign, 1) << game->name();
    EXPECT_GT(r.late_reward.diff, 10.0) << game->name();
    if (game->name() == "gg1") {
      EXPECT_EQ(r.verdict, Verdict::kHolds);
    }
  }
}

// The paper's claim holds for entropy-only on the Nash-path rate only (GG1 12/20,
// GG2 14/20 vs basic 0/20). Its late reward is LOWER than basic's (23.4 vs 57.5
// on GG1): a third of its runs lock into a collision loop at -1 per step, while
// basic's random-walk agents win the race to the goal about half the time.
TEST(QuickClaims, EntropyOnlyBeatsBasicOnNashPathsButNotOnReward) {
  for (const GamePtr& game : {MakeGG1(), MakeGG2()}) {
    const BeatResult r = Beats(Online(1, game, kEntropy), Online(1, game, kBasic));
    EXPECT_EQ(r.nash_rate.sign, 1) << game->name();
    EXPECT_LT(r.late_reward.diff, 0.0) << game->name();
    EXPECT_EQ(r.verdict, Verdict::kPartly) << game->name();
  }
}

// The claim fails for stigmergy-only: without the entropy term, Eq. (13) gives a
// non-goal move beta = 100/101 on every step, so nothing but the last move into a
// goal is learned and dummies only learn those last moves faster. Measured: 0/20
// Nash paths on both games, like basic; late reward 51.6 vs 57.5 (GG1).
TEST(QuickClaims, StigmergyOnlyDoesNotBeatBasic) {
  for (const GamePtr& game : {MakeGG1(), MakeGG2()}) {
    const CurveResult stigmergy = Online(1, game, kStigmergy);
    EXPECT_EQ(stigmergy.nash_paths(), 0) << game->name();
    EXPECT_NE(Beats(stigmergy, Online(1, game, kBasic)).verdict, Verdict::kHolds) << game->name();
  }
}

// Experiment 2 (a = 0.01): the Nash-path rate falls with every cut in dummies
// (measured GG1 15, 11, 6, 0 of 20; GG2 20, 11, 7, 0), and the maximum beats none
// significantly. Late reward is not monotone (lock-ins), see the report.
TEST(QuickClaims, MoreDummiesRaiseTheNashPathRate) {
  for (const GamePtr& game : {MakeGG1(), MakeGG2()}) {
    std::vector<CurveResult> curves;
    for (std::size_t i = 0; i < 4; ++i) curves.push_back(Online(2, game, i));
    for (std::size_t i = 1; i < 4; ++i) {
      EXPECT_GT(curves[i - 1].nash_paths(), curves[i].nash_paths()) << game->name() << " step " << i;
    }
    EXPECT_EQ(Beats(curves[0], curves[3]).nash_rate.sign, 1) << game->name();
  }
}

// Table 1's "the proposed algorithm reaches a Nash path 100 percent of the time"
// does not hold with the paper's L_R-I: some GG1 trials lock into a loop
// (measured 17/20). With L_R-eP (b = a/10) every trial gets there (20/20).
TEST(QuickClaims, ProposedReachesANashPathInEveryOfflineGG1TrialOnlyWithLrep) {
  const Scale quick = ScaleByName("quick");
  const TableRow& row = OfflineTables()[0].rows[3];
  ASSERT_EQ(row.agent1, "proposed");
  const GamePtr gg1 = MakeGG1();
  const CurveResult lri = RunSpec(gg1, TableSpec(row, quick), quick.offline_trials, false);
  const CurveResult lrep = RunSpec(gg1, TableSpec(row, quick, /*lrep=*/true), quick.offline_trials, false);
  EXPECT_LT(lri.nash_paths(), quick.offline_trials);
  EXPECT_GE(lri.nash_paths(), quick.offline_trials * 7 / 10);
  EXPECT_EQ(lrep.nash_paths(), quick.offline_trials);
}

}  // namespace
}  // namespace lamas
