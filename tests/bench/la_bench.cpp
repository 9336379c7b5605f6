// Benchmarks of the learning-automata engine (speed, not correctness):
// LA updates per second per core on GG1 with maximum dummies (issue target: 10
// million per second on one core of the 2-core CI machine).
// BM_TrainGG1ProposedMaxDummies is `lamas train --game gg1 --algorithm proposed
// --dummies max --episodes 1000 --runs 20 --threads 1` without writing its files:
// RunTraining, judging every episode's greedy policy included. Its ratio to the
// hand-written limit (hand_loop_bench.cpp) is issue 12's target 1.
// Run: build/bin/lamas_bench --benchmark_counters_tabular=true
//      scripts/bench_ratio.py     (the ratio, interleaved repetitions)
#include <benchmark/benchmark.h>

#include "common/algorithms/la_learner.hpp"
#include "common/automata/probability_table.hpp"
#include "common/experiments/train_runner.hpp"
#include "common/games/grid_games.hpp"

namespace lamas {
namespace {

void BM_ProposedGG1MaxDummies(benchmark::State& state) {
  const GamePtr game = MakeGG1();
  RunConfig config;  // proposed, a = 0.05, b = 0, K = 1, maximum dummies
  std::int64_t updates = 0;
  int run = 0;
  for (auto _ : state) {
    LaLearner learner(game, config, *LaVariantByName("proposed"), /*seed=*/1, run++);
    for (int e = 0; e < 200; ++e) updates += learner.run_episode(e).la_updates;
  }
  state.counters["la_updates_per_second"] =
      benchmark::Counter(static_cast<double>(updates), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ProposedGG1MaxDummies)->Unit(benchmark::kMillisecond);

void BM_TrainGG1ProposedMaxDummies(benchmark::State& state) {
  TrainRequest request;
  request.game = MakeGG1();
  request.config.algorithm = "proposed";  // a = 0.05, b = 0, K = 1, maximum dummies
  request.config.episodes = 1000;
  request.seed = 1;
  request.runs = 20;
  request.threads = 1;
  std::int64_t updates = 0;
  for (auto _ : state) {
    const TrainReport report = RunTraining(request);
    for (const RunOutcome& run : report.runs) updates += run.la_updates;
  }
  state.counters["la_updates_per_second"] =
      benchmark::Counter(static_cast<double>(updates), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_TrainGG1ProposedMaxDummies)->Iterations(1)->Unit(benchmark::kSecond);

void BM_SModelUpdateFourActions(benchmark::State& state) {
  const GamePtr game = MakeGG1();
  ProbabilityTable table(*game);
  const LinearScheme scheme = LinearScheme::RewardInaction(0.05);
  const AutomatonId id = table.automaton(game->start_state(), 0);
  int t = 0;
  for (auto _ : state) {
    table.update(id, t & 1, (t % 10) * 0.1, scheme);
    ++t;
  }
  state.SetItemsProcessed(t);
}
BENCHMARK(BM_SModelUpdateFourActions);

}  // namespace
}  // namespace lamas

BENCHMARK_MAIN();
