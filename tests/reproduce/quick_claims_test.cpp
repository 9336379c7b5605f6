// The whole `lamas reproduce --experiment all --scale quick` (in-process, seed 1:
// 10 runs of 1000 episodes per online curve, 20 offline trials of 2000 episodes)
// run once, then the seed paper's qualitative claims checked on its results and
// its outputs checked on disk. It is one test case because the run is the costly
// part (about 90 CPU seconds) and ctest runs every case in its own process; each
// claim is a function named after it, and a failure names the claim and game.
//
// Results are deterministic at a fixed seed, so each threshold is a statement
// about this implementation, chosen with a margin against what was measured
// (stated per claim). A paper claim that does not hold here is asserted as it is,
// and the function's name says so.
//
// "A beats B" uses the report's metrics (claims.hpp): late reward (agent 1's mean
// reward over the last 20% of episodes) and the Nash-path rate of the final greedy
// policy, each significant only beyond 1.96 standard errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "common/experiments/reproduce/claims.hpp"
#include "common/experiments/reproduce/presentation.hpp"
#include "common/experiments/reproduce/reproduce.hpp"
#include "tests/support/command_runner.hpp"

namespace lamas {
namespace {

namespace fs = std::filesystem;

const FigureData& Figure(const Results& results, int experiment, const std::string& game) {
  for (const FigureData& f : results.figures) {
    if (f.experiment->number == experiment && f.game->name() == game) return f;
  }
  throw std::runtime_error("no figure for experiment " + std::to_string(experiment) + " on " + game);
}

// Curve `index` (in the plan's order) of an experiment's figure.
const CurveResult& Curve(const Results& results, int experiment, const std::string& game, std::size_t index) {
  return results.curve(Figure(results, experiment, game).series.at(index).key);
}

const TableRowData& Row(const Results& results, int table, const std::string& label) {
  for (const TableData& t : results.tables) {
    if (t.table->number != table) continue;
    for (const TableRowData& r : t.rows) {
      if (r.row->label == label) return r;
    }
  }
  throw std::runtime_error("no row " + label + " in table " + std::to_string(table));
}

enum Ablation { kBasic = 0, kStigmergy = 1, kEntropy = 2, kProposed = 3 };
const char* const kGames[] = {"gg1", "gg2"};

// Measured: Nash path GG1 9/10 vs 6/10, GG2 10/10 vs 7/10; late reward GG1
// 80.2 vs 23.9, GG2 65.8 vs 45.6.
void ProposedBeatsEntropyOnly(const Results& results) {
  for (const char* game : kGames) {
    SCOPED_TRACE(std::string("proposed beats entropy-only on ") + game);
    const CurveResult& proposed = Curve(results, 1, game, kProposed);
    const CurveResult& entropy = Curve(results, 1, game, kEntropy);
    const BeatResult r = Beats(proposed, entropy);
    EXPECT_GT(proposed.nash_paths(), entropy.nash_paths());
    EXPECT_GE(proposed.nash_paths(), 8);
    EXPECT_GT(r.late_reward.diff, 10.0);
  }
}

// The paper's claim holds for entropy-only on the Nash-path rate (measured GG1
// 6/10, GG2 7/10 vs basic 0/10, significant) but not on late reward, which is
// LOWER than basic's (GG1 23.9 vs 58.8, GG2 45.6 vs 52.8): part of its runs lock into a collision loop at -1 per step,
// while basic's random-walk agents win the race to the goal about half the time.
void EntropyOnlyBeatsBasicOnNashPathsOnly(const Results& results) {
  for (const char* game : kGames) {
    SCOPED_TRACE(std::string("entropy-only beats basic on Nash paths on ") + game);
    const CurveResult& entropy = Curve(results, 1, game, kEntropy);
    const CurveResult& basic = Curve(results, 1, game, kBasic);
    const BeatResult r = Beats(entropy, basic);
    EXPECT_EQ(basic.nash_paths(), 0);
    EXPECT_GE(entropy.nash_paths(), 4);
    EXPECT_EQ(r.nash_rate.sign, 1);
    EXPECT_LT(r.late_reward.diff, 0.0);
  }
}

// The claim fails for stigmergy-only: without the entropy term, Eq. (13) gives a
// non-goal move beta = 100/101 on every step, so only the last move into a goal
// is learned, and dummies only learn those last moves faster. Measured: 0/10 Nash
// paths on both games, like basic.
void StigmergyOnlyDoesNotBeatBasic(const Results& results) {
  for (const char* game : kGames) {
    SCOPED_TRACE(std::string("stigmergy-only does not beat basic on ") + game);
    const CurveResult& stigmergy = Curve(results, 1, game, kStigmergy);
    EXPECT_EQ(stigmergy.nash_paths(), 0);
    EXPECT_NE(Beats(stigmergy, Curve(results, 1, game, kBasic)).verdict, Verdict::kHolds);
  }
}

// Experiment 2 (a = 0.01): the Nash-path rate does not rise with any cut in
// dummies and the maximum beats zero dummies significantly (measured GG1 8, 4, 1, 0 of
// 10; GG2 10, 6, 3, 0). Late reward is not monotone (lock-ins), see the report.
void MoreDummiesRaiseTheNashPathRate(const Results& results) {
  for (const char* game : kGames) {
    SCOPED_TRACE(std::string("more dummies raise the Nash-path rate on ") + game);
    std::vector<int> paths;
    for (std::size_t i = 0; i < 4; ++i) paths.push_back(Curve(results, 2, game, i).nash_paths());
    for (std::size_t i = 1; i < 4; ++i) EXPECT_GE(paths[i - 1], paths[i]) << "step " << i;
    EXPECT_GT(paths[0], paths[2]);
    EXPECT_EQ(Beats(Curve(results, 2, game, 0), Curve(results, 2, game, 3)).nash_rate.sign, 1);
  }
}

// Table 1: "both agents employ Nash-Q ... or the proposed algorithm, a Nash path
// is reached 100 percent of the time". It holds for Nash-Q (20/20). For the
// proposed algorithm it does not hold with the paper's L_R-I: some trials lock
// into a loop (measured 17/20); with L_R-eP (b = a/10) every trial gets there.
void OfflineGG1NashPathInEveryTrialForNashQAndForProposedOnlyWithLrep(const Results& results) {
  SCOPED_TRACE("offline GG1: a Nash path in every trial");
  const CurveResult& nash_q = results.curve(Row(results, 1, "Nash-Q / Nash-Q").key);
  EXPECT_EQ(nash_q.nash_paths(), static_cast<int>(nash_q.runs.size()));
  const TableRowData& proposed = Row(results, 1, "proposed / proposed");
  const CurveResult& lri = results.curve(proposed.key);
  const CurveResult& lrep = results.curve(proposed.lrep_key);
  const int trials = static_cast<int>(lri.runs.size());
  EXPECT_EQ(trials, 20);
  EXPECT_LT(lri.nash_paths(), trials);
  EXPECT_GE(lri.nash_paths(), trials * 7 / 10);
  EXPECT_EQ(lri.nash_paths() + lri.locked_runs(), trials) << "every L_R-I miss is a lock-in";
  EXPECT_EQ(lrep.nash_paths(), trials);
}

bool MatplotlibAvailable() {
  for (const char* python : {"python3", "/usr/bin/python3"}) {
    const std::string probe = std::string(python) + " -c 'import matplotlib' >/dev/null 2>&1";
    if (std::system(probe.c_str()) == 0) return true;
  }
  return false;
}

int LineCount(const std::string& path) {
  std::ifstream in(path);
  int lines = 0;
  for (std::string line; std::getline(in, line);) ++lines;
  return lines;
}

// The plot clips bands to a metric's possible range (presentation.hpp): a range
// that is too tight would cut real data. Every plotted mean must lie inside it.
void EveryPlottedMeanLiesInItsAxisPossibleRange(const Results& results) {
  for (const FigureData& f : results.figures) {
    const FigureSpec spec = MakeFigureSpec(f, /*lrep=*/false);
    for (std::size_t m = 0; m < f.experiment->metrics.size(); ++m) {
      const MetricRange range = m == 0 ? spec.y_range : spec.y2_range;
      ASSERT_LT(range.lo, range.hi) << spec.file;
      for (const PlottedSeries& s : f.series) {
        const std::vector<double>& mean = results.curve(s.key).of(f.experiment->metrics[m]).mean;
        ASSERT_FALSE(mean.empty()) << spec.file;
        const auto [low, high] = std::minmax_element(mean.begin(), mean.end());
        EXPECT_GE(*low, range.lo) << spec.file << " " << s.series.label;
        EXPECT_LE(*high, range.hi) << spec.file << " " << s.series.label;
      }
    }
  }
}

void WritesEveryOutput(const Results& results, const std::string& dir) {
  SCOPED_TRACE("outputs in " + dir);
  const bool figures = MatplotlibAvailable();
  for (const FigureData& f : results.figures) {
    char name[32];
    std::snprintf(name, sizeof name, "exp%02d_%s.csv", f.experiment->number, f.game->name().c_str());
    const std::string csv = dir + "/" + name;
    ASSERT_TRUE(fs::exists(csv)) << csv;
    EXPECT_EQ(LineCount(csv), results.scale.online_episodes + 1) << csv;  // header + one row per episode
    EXPECT_EQ(testing::ReadText(csv).rfind("episode,", 0), 0u) << csv;
    const std::string png = dir + "/fig" + (FigureOf(*f.experiment, f.game->name()).size() == 1 ? "0" : "") +
                            FigureOf(*f.experiment, f.game->name()) + "_" + f.game->name() + ".png";
    if (figures) {
      ASSERT_TRUE(fs::exists(png)) << png;
      EXPECT_EQ(testing::ReadText(png).substr(1, 3), "PNG") << png;
    }
  }
  for (const char* file : {"table1_gg1.csv", "table2_gg2.csv", "speed.csv", "summary.json"}) {
    EXPECT_TRUE(fs::exists(dir + "/" + file)) << file;
  }
  const std::string report = testing::ReadText(dir + "/report.md");
  for (int e = 1; e <= 10; ++e) {
    EXPECT_NE(report.find("## Experiment " + std::to_string(e) + " "), std::string::npos) << "experiment " << e;
  }
  for (const char* heading : {"### Table 1 (GG1)", "### Table 2 (GG2)", "## Speed of reaching the optimal policy",
                              "## Learned joint policy of a typical run", "## Beyond the paper"}) {
    EXPECT_NE(report.find(heading), std::string::npos) << heading;
  }
  if (figures) {
    EXPECT_EQ(report.find("**Figures missing:**"), std::string::npos);
  } else {
    EXPECT_NE(report.find("**Figures missing:**"), std::string::npos) << "the report says why there are no figures";
  }
}

TEST(QuickReproduction, AllExperimentsShowThePapersQualitativeClaimsAndWriteEveryOutput) {
  testing::TempDir dir;
  ReproduceRequest request;
  request.experiment = "all";
  request.scale = "quick";
  request.out = dir.path();
  request.quiet = true;
  const Results results = Reproduce(request);
  ASSERT_EQ(results.figures.size(), 20u);  // Experiments 1-10 on GG1 and GG2
  ASSERT_EQ(results.tables.size(), 2u);

  ProposedBeatsEntropyOnly(results);
  EntropyOnlyBeatsBasicOnNashPathsOnly(results);
  StigmergyOnlyDoesNotBeatBasic(results);
  MoreDummiesRaiseTheNashPathRate(results);
  OfflineGG1NashPathInEveryTrialForNashQAndForProposedOnlyWithLrep(results);
  EveryPlottedMeanLiesInItsAxisPossibleRange(results);
  WritesEveryOutput(results, dir.path());
}

}  // namespace
}  // namespace lamas
