// Pinned table hashes: run 0's `table_sha256` after 100 episodes (seed 7) for
// configurations that cover every path of the LA engine (entropy scale K = 1,
// K = 2, a growing non-integer K, walking dummies, the cumulative normalisation,
// GG2's stochastic barrier). The values were taken from the portable -O3 build
// before the speed work of issue 12 (the hoisted draws, the cached Eq. 13
// denominators, the inline S-model update, the Nash-path memo); any change to
// the engine's arithmetic or to the order of its draws fails here. The same
// figures are `lamas train ... --episodes 100 --runs 1 --seed 7 --json`'s.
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
     "2df443dbb3dedda0e0efd17987a0ec76346e81356206cd76936eb057226b04b9"},
    {"gg2_proposed", true, "proposed", 1.0, 0.0, DummyMode::kAnchored, -1, Normalization::kImmediate,
     "dff3a3f5ac09428e3d83be260c947ec66c8f12667c5cf18dea1e97bbb6ceab9b"},
    {"gg1_proposed_K2", false, "proposed", 2.0, 0.0, DummyMode::kAnchored, -1, Normalization::kImmediate,
     "d342aaba780f4f5959e5bd7218914569a5846cafd5e74c57e54884cd48897119"},
    {"gg2_entropy_K1.5_growing", true, "entropy", 1.5, 0.01, DummyMode::kAnchored, -1,
     Normalization::kImmediate, "9aa0e02b7796072de38ef054297ec0ba15e7ef9f8230d0965c9aa067c3ad420f"},
    {"gg1_proposed_walking8", false, "proposed", 1.0, 0.0, DummyMode::kWalking, 8, Normalization::kImmediate,
     "cbe512542d9d72916cf658f0d0a66a799eadc595d6dde8632ea41b0c2cf14467"},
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
