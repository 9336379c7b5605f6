// Checkpoint figures for the README (issue 5): the time to capture, write
// (encode, SHA-256, write, fsync, two renames, directory fsync) and load
// (read, verify, parse, validate, restore) a store checkpoint, and its size, for
// GG1 and for a large grid game (8x8, 3 agents). Not a test: run
//   build/bin/checkpoint_bench --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <memory>

#include "common/games/game_file.hpp"
#include "common/games/grid_game.hpp"
#include "common/games/grid_games.hpp"
#include "common/persistence/checkpoint.hpp"
#include "tests/persistence/checkpoint_testing.hpp"

namespace lamas {
namespace {

constexpr char kGrid8x8Three[] =
    "name: grid8x8x3\n"
    "A . . . . . . b\n. . . . . . . .\n. . . . . . . .\n. . . c . . . .\n"
    ". . . . C . . .\n. . . . . . . .\n. . . . . . . .\nB . . . . . . a\n";

struct Fixture {
  GamePtr game;
  std::string hash;
  std::unique_ptr<ProbabilityTable> table;
  proto::StoreCheckpoint checkpoint;
};

// Built once per game: the 8x8 grid has ~250k states.
const Fixture& Get(int which) {
  static Fixture fixtures[2];
  Fixture& f = fixtures[which];
  if (!f.game) {
    f.game = which == 0 ? MakeGG1() : std::make_shared<GridGame>(ParseGridLayout(kGrid8x8Three));
    f.hash = Sha256Hex(f.game->name());  // GameHash would enumerate 16M joint actions
    f.table = std::make_unique<ProbabilityTable>(
        testing::LearnedTable(*f.game, /*updates=*/20000, /*seed=*/1));
    f.checkpoint = testing::SampleCheckpoint(*f.table, f.hash, /*step=*/1000);
  }
  return f;
}

void Describe(benchmark::State& state, const Fixture& f) {
  state.SetLabel(f.game->name());
  state.counters["automata"] = f.table->num_automata();
  state.counters["file_bytes"] = static_cast<double>(EncodeCheckpoint(f.checkpoint).size());
}

void BM_Capture(benchmark::State& state) {
  const Fixture& f = Get(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    benchmark::DoNotOptimize(CheckpointFromTable(*f.table, f.hash));
  }
  Describe(state, f);
}

void BM_Write(benchmark::State& state) {
  const Fixture& f = Get(static_cast<int>(state.range(0)));
  testing::ScratchDir dir("ckpt-bench");
  CheckpointWriter writer(dir.file("store.ckpt"));
  for (auto _ : state) writer.write(f.checkpoint);
  Describe(state, f);
}

// The message into the file's bytes (frame, SHA-256 of the payload).
void BM_Encode(benchmark::State& state) {
  const Fixture& f = Get(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(EncodeCheckpoint(f.checkpoint));
  Describe(state, f);
}

// What an async store spends on most of its checkpoints: written, not synced
// (it syncs every --checkpoint-sync-seconds).
void BM_WriteUnsynced(benchmark::State& state) {
  const Fixture& f = Get(static_cast<int>(state.range(0)));
  testing::ScratchDir dir("ckpt-bench");
  CheckpointWriter writer(dir.file("store.ckpt"));
  for (auto _ : state) writer.write(f.checkpoint, /*sync=*/false);
  Describe(state, f);
}

// The table's fingerprint (table_sha256), which every full checkpoint carries.
void BM_TableSha256(benchmark::State& state) {
  const Fixture& f = Get(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(f.table->sha256());
  state.SetBytesProcessed(state.iterations() *
                          static_cast<std::int64_t>(f.table->values().size_bytes()));
  Describe(state, f);
}

void BM_Load(benchmark::State& state) {
  const Fixture& f = Get(static_cast<int>(state.range(0)));
  testing::ScratchDir dir("ckpt-bench");
  const std::string path = dir.file("store.ckpt");
  WriteCheckpointAtomically(path, f.checkpoint);
  ProbabilityTable restored(*f.game);
  for (auto _ : state) {
    std::string why;
    const auto loaded = LoadLatestCheckpoint(path, &why, [&](const proto::StoreCheckpoint& c) {
      return ValidateAgainst(c, restored, f.hash);
    });
    if (!loaded) state.SkipWithError(why.c_str());
    RestoreTable(*loaded, restored);
  }
  Describe(state, f);
}

BENCHMARK(BM_Capture)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Write)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Encode)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_WriteUnsynced)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TableSha256)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Load)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace lamas

BENCHMARK_MAIN();
