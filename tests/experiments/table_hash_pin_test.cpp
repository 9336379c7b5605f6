// Pinned table hashes: run 0's `table_sha256` after 100 episodes (seed 7) for
// configurations that cover every path of the LA engine (entropy scale K = 1,
// K = 2, a growing non-integer K, walking dummies, the cumulative normalisation,
// GG2's stochastic barrier). The values were taken from the portable -O3 build
// before the speed work of issue 12 (the hoisted draws, the cached Eq. 13
// denominators, the inline S-model update, the Nash-path memo), and taken
// again when log2 and pow became the portable Log2 and Pow (portable_math.hpp,
// 20 Dec 2026: every entropy configuration changed; gg1_proposed_K2 and the
// entropy-free stigmergy run kept theirs); any change to the engine's
// arithmetic or to the order of its draws fails here. The same figures are
// `lamas train ... --episodes 100 --runs 1 --seed 7 --json`'s.
#include <gtest/gtest.h>

#include <string>

#include "common/experiments/train_runner.hpp"
#include "common/games/grid_games.hpp"

namespace lamas {
namespace {

struct Pin {
  const char* name;
  bool gg2;
  const char* algorithm;
  double K;
  double K_growth;
  DummyMode mode;
  int dummies;
  Normalization normalization;
  const char* table_sha256;
};

constexpr Pin kPins[] = {
    {"gg1_proposed", false, "proposed", 1.0, 0.0, DummyMode::kAnchored, -1, Normalization::kImmediate,
     "bb865e3bdfa1f04b900275fb97a8ad7657cab3c6d362edc146354efffabd474c"},
    {"gg2_proposed", true, "proposed", 1.0, 0.0, DummyMode::kAnchored, -1, Normalization::kImmediate,
     "62fe881cee4f9e0e67628e4122a1adb582bf123cdb74c6545aa6945eb4f22536"},
    {"gg1_proposed_K2", false, "proposed", 2.0, 0.0, DummyMode::kAnchored, -1, Normalization::kImmediate,
     "d342aaba780f4f5959e5bd7218914569a5846cafd5e74c57e54884cd48897119"},
    {"gg2_entropy_K1.5_growing", true, "entropy", 1.5, 0.01, DummyMode::kAnchored, -1,
     Normalization::kImmediate, "c7fd6c86f242139ff9957b0551b40d88a49e8142936c4bad6acb0eb5f88ddf43"},
    {"gg1_proposed_walking8", false, "proposed", 1.0, 0.0, DummyMode::kWalking, 8, Normalization::kImmediate,
     "285b092feb419ba40621452368b14091af790e2f0067828c8bd08c3e859b192c"},
    {"gg2_stigmergy_cumulative", true, "stigmergy", 1.0, 0.0, DummyMode::kAnchored, -1,
     Normalization::kCumulative, "6833003058efcec90d47a5963c987863597159e62f0514ff0f56a17fb324b416"},
};

TEST(TableHashPin, EngineTablesEqualThePortableBuildsPinnedHashes) {
  for (const Pin& pin : kPins) {
    TrainRequest request;
    request.game = pin.gg2 ? MakeGG2() : MakeGG1();
    request.config.algorithm = pin.algorithm;
    request.config.episodes = 100;
    request.config.K = pin.K;
    request.config.K_growth = pin.K_growth;
    request.config.dummy_mode = pin.mode;
    request.config.dummy_states = pin.dummies;
    request.config.normalization = pin.normalization;
    request.seed = 7;
    request.runs = 1;
    request.threads = 1;
    EXPECT_EQ(RunTraining(request).runs.at(0).table_sha256, pin.table_sha256) << pin.name;
  }
}

}  // namespace
}  // namespace lamas
