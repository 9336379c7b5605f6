// `lamas reproduce --experiment scaling --scale quick` (in-process, seed 1, 6 runs
// per cell; scaling.cpp lists the episodes per game) run once, then the findings
// the quick study measures robustly, and its outputs on disk. One test case: the
// run is the costly part and ctest runs each case in its own process.
//
// Results are deterministic at a fixed seed; each threshold is stated beside the
// value measured at seed 1 and leaves a margin of about two runs per cell.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "common/experiments/reproduce/reproduce.hpp"
#include "common/games/game_file.hpp"
#include "common/games/registry.hpp"
#include "common/games/scaling_games.hpp"
#include "tests/support/command_runner.hpp"

namespace lamas {
namespace {

namespace fs = std::filesystem;

const char* const kTwoAgentGrids[] = {"gg1", "gg2", "grid4", "grid5", "grid6"};

// Measured: 5, 6, 6, 5, 6 of 6 runs end with NashConv <= 0.01.
void PapersConfigurationSolvesEveryTwoAgentGridUpTo6x6(const ScalingResults& r) {
  for (const char* game : kTwoAgentGrids) {
    SCOPED_TRACE(std::string("the paper's configuration solves ") + game);
    EXPECT_GE(r.cell(game, "anchored").solved(), 4);
  }
}

// Measured over the five two-agent grids: proposed 28 of 30 solved, entropy-only 1.
void StigmergyNotEntropyIsWhatScales(const ScalingResults& r) {
  int proposed = 0, entropy = 0;
  for (const char* game : kTwoAgentGrids) {
    proposed += r.cell(game, "anchored").solved();
    entropy += r.cell(game, "entropy").solved();
  }
  EXPECT_GE(proposed, entropy + 18) << "proposed " << proposed << ", entropy only " << entropy;
}

// Measured: 8 walking groups solve 0/6 on grid5 and grid6 and touch 0.15 of the
// 3-agent grid's automata in the first tenth of the run, where maximum anchored
// dummies touch 1.00.
void AFixedDummyBudgetBreaksAsStatesGrow(const ScalingResults& r) {
  EXPECT_LE(r.cell("grid5", "walking8").solved() + r.cell("grid6", "walking8").solved(), 2);
  auto early_touched = [&](const char* variant) {
    double sum = 0;
    const ScalingCell& c = r.cell("grid4x3", variant);
    for (const ScalingRun& run : c.runs) sum += run.touched.at(1);
    return sum / static_cast<double>(c.runs.size());
  };
  EXPECT_LT(early_touched("walking8"), 0.5);
  EXPECT_GT(early_touched("anchored"), 0.95);
}

// Measured: no learner ends a run with NashConv <= 0.01 on the random games; the
// paper's configuration ends at NashConv 19.8 on average with 98% of its automata
// certain: the automata collapse onto a policy that is not an equilibrium.
void RandomGamesCollapseOntoNonEquilibria(const ScalingResults& r) {
  const ScalingCell& c = r.cell("random50", "anchored");
  EXPECT_LE(c.solved(), 1);
  double conv = 0, certain = 0;
  for (const ScalingRun& run : c.runs) {
    conv += run.final_nash_conv / static_cast<double>(c.runs.size());
    certain += run.certain.back() / static_cast<double>(c.runs.size());
  }
  EXPECT_GT(conv, 5.0);
  EXPECT_GT(certain, 0.8);
}

// Measured: L_R-eP locks 0 runs on the grids (L_R-I: 2) and solves 35 of 36
// grid runs (L_R-I: 32).
void LrepLocksInNoMoreThanLri(const ScalingResults& r) {
  int lrep = 0, lri = 0;
  for (const ScalingCell& c : r.cells) {
    if (!r.scale.games[c.game].grid) continue;
    const std::string& id = r.scale.variants[c.variant].id;
    if (id == "lrep") lrep += c.locked();
    if (id == "anchored") lri += c.locked();
  }
  EXPECT_LE(lrep, 1);
  EXPECT_LE(lrep, lri);
}

void WritesEveryOutput(const ScalingResults& r, const std::string& dir) {
  for (const char* name : {"report.md", "summary.json", "scaling_ladder_solved.csv", "scaling_grid5_nashconv.csv",
                           "scaling_random50_certain.csv"}) {
    EXPECT_TRUE(fs::exists(fs::path(dir) / name)) << name;
  }
  // The ladder's game files load and are the games that were run.
  EXPECT_EQ(GameHash(*LoadGame(dir + "/grid5.grid")), GameHash(*MakeCornerGrid(5, 2)));
  EXPECT_EQ(GameHash(*LoadGame(dir + "/random50.textproto")),
            GameHash(*r.scale.games.back().make(r.seed, 0)));
  std::ifstream report(dir + "/report.md");
  const std::string text((std::istreambuf_iterator<char>(report)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("## grid4x3"), std::string::npos);
  EXPECT_NE(text.find("n/a: Nash-Q needs a two-player game"), std::string::npos);
}

TEST(QuickScalingStudy, ShowsWhereTheProposedMethodScalesAndWritesEveryOutput) {
  testing::TempDir dir;
  ReproduceRequest request;
  request.experiment = "scaling";
  request.scale = "quick";
  request.out = dir.path();
  request.quiet = true;
  request.threads = 2;
  const ScalingResults results = ReproduceScaling(request);
  ASSERT_EQ(results.cells.size(), results.scale.games.size() * results.scale.variants.size());

  PapersConfigurationSolvesEveryTwoAgentGridUpTo6x6(results);
  StigmergyNotEntropyIsWhatScales(results);
  AFixedDummyBudgetBreaksAsStatesGrow(results);
  RandomGamesCollapseOntoNonEquilibria(results);
  LrepLocksInNoMoreThanLri(results);
  WritesEveryOutput(results, dir.path());
}

}  // namespace
}  // namespace lamas
