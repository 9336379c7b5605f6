#include "tests/dds/wire_samples.hpp"
#include "common/algorithms/run_config.hpp"
#include "common/protocol/shard_view.hpp"

namespace lamas::dds::testing {

double ExpectedFirstProbability(std::uint32_t shard, std::uint64_t version) {
  return 0.25 / (1.0 + static_cast<double>(version) + shard);
}

wire::AutomatonShard MakeShard(std::uint32_t shard, std::uint64_t version) {
  wire::AutomatonShard sample;
  sample.shard(shard);
  sample.run_id(42);
  sample.game_hash("test");
  sample.version(version);
  sample.first_automaton(shard * kTestShardSize);
  sample.count(kTestShardSize);
  sample.num_actions(std::vector<std::uint8_t>(kTestShardSize, kTestActions));
  const double w = ExpectedFirstProbability(shard, version);
  auto& p = sample.probabilities();
  for (std::uint32_t k = 0; k < kTestShardSize; ++k) p.insert(p.end(), {w, w, w, 1.0 - 3 * w});
  return sample;
}

wire::GameSpec MakeGameSpec(std::uint64_t run_id) {
  wire::GameSpec spec;
  spec.protocol_version(wire::WIRE_PROTOCOL_VERSION);
  spec.run_id(run_id);
  spec.game_hash("0123456789abcdef0123456789abcdef0123456789abcdef0123456789abcdef");
  spec.game_name("grid_game_1");
  spec.num_agents(2);
  spec.game_definition(std::vector<std::uint8_t>(200000, 0x5a));  // > 64 kB: fragmented
  for (const auto& [name, value] : ToParameters(RunConfig{})) {
    wire::RunParameter p;
    p.name(name);
    p.value(value);
    spec.parameters().push_back(p);
  }
  spec.mode(wire::RUN_MODE_LOCKSTEP);
  spec.total_automata(142);
  spec.shard_size(kTestShardSize);
  return spec;
}

}  // namespace lamas::dds::testing
