// File: run_spec.hpp
// The run as the networked processes see it (design.md section 2): the game, the
// run configuration and the run's identity, converted to and from the durable
// GameSpec sample the referee publishes. Agents, walkers and the store need only
// the DDS domain: they build their RunSpec from GameSpec and refuse a run whose
// protocol version or game hash they do not match (UsageError, exit code 2).
//
// The game travels as bytes (GameSpec.game_definition). Games whose full model
// is small go as the engine's deterministic protobuf encoding of MarkovGameDef,
// so the wire hash equals GameHash() (what `lamas games describe` prints); grid
// games too large to enumerate (e.g. 8x8 with 3 agents: 250k states, 16M joint
// actions) go as their layout text behind the kGridPayloadMagic line. The hash is
// always the SHA-256 of the bytes.
//
//   RunSpec spec = MakeRunSpec(LoadGame("gg1"), config, /*seed=*/1, RunMode::kLockstep, run_id);
//   wire::GameSpec sample = ToGameSpec(spec);
//   RunSpec same = FromGameSpec(sample, /*expect_game_hash=*/"");   // in a walker
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "common/algorithms/la_step.hpp"
#include "common/algorithms/learner.hpp"
#include "common/protocol/partition_map.hpp"
#include "common/proto/checkpoint.pb.h"
#include "lamas_wire.h"

namespace lamas::protocol {

enum class RunMode { kLockstep, kAsync };

// First line of a grid-layout game payload.
inline constexpr const char* kGridPayloadMagic = "#lamas-grid-layout v1\n";
// Games with at most this many (state, joint action) tuples travel as MarkovGameDef.
inline constexpr std::int64_t kMaxTabularTuples = 200000;

struct RunSpec {
  GamePtr game;
  RunConfig config;
  LaVariant variant;
  std::uint64_t seed = 1;
  std::uint64_t run_id = 0;
  RunMode mode = RunMode::kLockstep;
  // The game on the wire, shared by every RunSpec of the game in this process
  // (a simulator holds one per role: a copy each would be the game's size each).
  std::shared_ptr<const std::vector<std::uint8_t>> game_bytes;
  std::string game_hash;    // hex SHA-256 of game_bytes
  int dummy_groups = 0;     // resolved: 0 when the variant has no dummies
  std::uint32_t total_automata = 0;
  std::uint32_t shard_size = 0;
  int partitions = 1;       // store partitions (partition_map.hpp)

  // The LA parameters (LaParamsFromConfig), built once by MakeRunSpec: building
  // them computes Eq. (13)'s denominators (Pow, about 1 us each) and the reward
  // bounds, too slow for every batch or step.
  LaParams la_params;
  const LaParams& params() const { return la_params; }
  // The randomness of run 0 (a networked run is `lamas train --runs 1`).
  CounterRng rng() const { return CounterRng(seed, 0); }
};

// Throws UsageError for what the networked system does not run: algorithms
// other than the four LA ones, cumulative reward normalisation (its reward
// history is state shared by every actor) and walking dummies (their positions
// would have to travel on the wire: see docs/protocol.md, "Limits").
// `partitions`: the store processes the table is split over (partition_map.hpp);
// UsageError when the game has fewer states than that.
RunSpec MakeRunSpec(GamePtr game, const RunConfig& config, std::uint64_t seed, RunMode mode,
                    std::uint64_t run_id, int partitions = 1);

wire::GameSpec ToGameSpec(const RunSpec& spec);

// Checks the protocol version, that the hash matches the bytes and, when not
// empty, `expect_game_hash`; rebuilds the game. Throws UsageError naming the field.
RunSpec FromGameSpec(const wire::GameSpec& sample, const std::string& expect_game_hash);
// Only the run configuration of a GameSpec (no game decoded): for the monitor.
RunConfig ConfigOfGameSpec(const wire::GameSpec& sample);

// The run configuration in the store's checkpoint (StoreCheckpoint.config, the
// same (name, text) list as GameSpec.parameters), and the reason a checkpoint
// of another configuration must not be resumed: "" when it holds `config`,
// else one phrase naming the first field that differs.
void WriteRunConfig(const RunConfig& config, proto::StoreCheckpoint& checkpoint);
std::string RefuseRunConfig(const proto::StoreCheckpoint& checkpoint, const RunConfig& config);

// The game payload and its decoding (exposed for tests and `lamas launch`).
std::vector<std::uint8_t> EncodeGame(const MarkovGame& game);
GamePtr DecodeGame(const std::vector<std::uint8_t>& bytes);
std::string PayloadHash(const std::vector<std::uint8_t>& bytes);

// A fresh, non-zero run identifier (an identity, not a source of randomness).
std::uint64_t FreshRunId();

const char* ModeName(RunMode mode);
// "lockstep" | "async"; throws UsageError naming `flag`.
RunMode ParseMode(const std::string& value, const std::string& flag);


}  // namespace lamas::protocol
