// The measured costs behind the simulator's CostModel (common/sim/simulation.hpp,
// docs/simulator.md): what each real component of the networked roles costs per
// unit of work on GG1 (proposed algorithm, maximum dummies).
//   build/bin/lamas_sim_costs_bench --benchmark_repetitions=3
#include <benchmark/benchmark.h>

#include "common/games/registry.hpp"
#include "common/persistence/checkpoint.hpp"
#include "common/persistence/checkpoint_table.hpp"
#include "common/protocol/run_spec.hpp"
#include "common/protocol/step_rules.hpp"
#include "common/protocol/store_core.hpp"
#include "common/protocol/table_replica.hpp"

namespace lamas::protocol {
namespace {

RunSpec Spec() {
  RunConfig config;
  config.algorithm = "proposed";
  config.episodes = 50;
  return MakeRunSpec(LoadGame("gg1"), config, /*seed=*/1, RunMode::kAsync, /*run_id=*/7);
}

wire::ReinforcementBatch Batch(const RunSpec& spec, const ProbabilityTable& table, int n) {
  wire::ReinforcementBatch batch;
  batch.source("walker-0");
  batch.run_id(spec.run_id);
  batch.game_hash(spec.game_hash);
  for (int k = 0; k < n; ++k) {
    wire::Reinforcement r;
    r.automaton(static_cast<std::uint32_t>(k % table.num_automata()));
    r.action(0);
    r.beta(0.25);
    batch.reinforcements().push_back(r);
  }
  return batch;
}

// The store: one reinforcement checked and applied (async ingest).
void BM_StoreApplyPerUpdate(benchmark::State& state) {
  const RunSpec spec = Spec();
  ProbabilityTable table(*spec.game);
  StoreCounters counters;
  std::vector<std::uint8_t> changed(NumShards(spec), 0);
  const wire::ReinforcementBatch batch = Batch(spec, table, 2048);
  for (auto _ : state) benchmark::DoNotOptimize(ApplyBatch(spec, SeatOf(spec, 0), batch, table, counters, changed));
  state.SetItemsProcessed(state.iterations() * 2048);
}
BENCHMARK(BM_StoreApplyPerUpdate);

// The store: one shard cut from the table (GG1: one shard of every automaton).
void BM_ShardEncodePerAutomaton(benchmark::State& state) {
  const RunSpec spec = Spec();
  ProbabilityTable table(*spec.game);
  for (auto _ : state) benchmark::DoNotOptimize(MakeShard(spec, table, 0, 1, 1));
  state.SetItemsProcessed(state.iterations() * table.num_automata());
}
BENCHMARK(BM_ShardEncodePerAutomaton);

// Every other role: a shard checked and copied into its replica.
void BM_ShardDecodePerAutomaton(benchmark::State& state) {
  const RunSpec spec = Spec();
  ProbabilityTable table(*spec.game);
  TableReplica replica(spec);
  const wire::AutomatonShard shard = MakeShard(spec, table, 0, 1, 1);
  for (auto _ : state) benchmark::DoNotOptimize(replica.apply(shard));
  state.SetItemsProcessed(state.iterations() * table.num_automata());
}
BENCHMARK(BM_ShardDecodePerAutomaton);

// The store's checkpoint: the table into the message and its frame.
void BM_CheckpointPerAutomaton(benchmark::State& state) {
  const RunSpec spec = Spec();
  ProbabilityTable table(*spec.game);
  for (auto _ : state) {
    const proto::StoreCheckpoint c = CheckpointFromTable(table, spec.game_hash);
    benchmark::DoNotOptimize(EncodeCheckpoint(c));
  }
  state.SetItemsProcessed(state.iterations() * table.num_automata());
}
BENCHMARK(BM_CheckpointPerAutomaton);

void BM_AgentAction(benchmark::State& state) {
  const RunSpec spec = Spec();
  ProbabilityTable table(*spec.game);
  std::uint64_t step = 0;
  for (auto _ : state) benchmark::DoNotOptimize(RealAction(spec, table, step++, spec.game->start_state(), 0));
}
BENCHMARK(BM_AgentAction);

void BM_AgentUpdate(benchmark::State& state) {
  const RunSpec spec = Spec();
  ProbabilityTable table(*spec.game);
  const int joint[2] = {0, 0};
  const ActorMove move = RealTransition(spec, 0, spec.game->start_state(), joint);
  for (auto _ : state) benchmark::DoNotOptimize(RealUpdate(spec, table, spec.params(), move, 0));
}
BENCHMARK(BM_AgentUpdate);

// A walker: every dummy group's updates of one step, per reinforcement.
void BM_WalkerPerUpdate(benchmark::State& state) {
  const RunSpec spec = Spec();
  ProbabilityTable table(*spec.game);
  DummyLayout layout(spec);
  std::vector<int> groups;
  for (int g = 0; g < layout.num_groups(); ++g) groups.push_back(g);
  std::vector<PendingUpdate> out;
  std::uint64_t step = 0;
  std::int64_t updates = 0;
  for (auto _ : state) {
    out.clear();
    DummyUpdates(spec, table, layout, spec.params(), step++, groups, out);
    updates += static_cast<std::int64_t>(out.size());
  }
  state.SetItemsProcessed(updates);
}
BENCHMARK(BM_WalkerPerUpdate);

}  // namespace
}  // namespace lamas::protocol

BENCHMARK_MAIN();
