#include "common/protocol/run_spec.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <deque>
#include <memory>
#include <mutex>

#include "common/algorithms/dummy_agents.hpp"
#include "common/algorithms/la_learner.hpp"
#include "common/automata/probability_table.hpp"
#include "common/core/counter_rng.hpp"
#include "common/core/error.hpp"
#include "common/core/sha256.hpp"
#include "common/games/game_file.hpp"
#include "common/games/grid_game.hpp"
#include "common/proto/markov_game.pb.h"
#include "common/protocol/shard_view.hpp"

namespace lamas::protocol {
namespace {

std::vector<std::uint8_t> Bytes(const std::string& text) { return {text.begin(), text.end()}; }

void FillDerived(RunSpec& spec) {
  const int groups = ResolveDummyStates(*spec.game, spec.config.dummy_states);
  spec.dummy_groups = spec.variant.use_dummies ? groups : 0;
  const ProbabilityTable table(*spec.game);
  spec.total_automata = static_cast<std::uint32_t>(table.num_automata());
  int max_actions = 1;
  for (AutomatonId a = 0; a < static_cast<AutomatonId>(table.num_automata()); ++a) {
    max_actions = std::max(max_actions, table.num_actions(a));
  }
  spec.shard_size = PartitionedShardSize(spec.total_automata, spec.game->num_agents(),
                                         spec.partitions, max_actions);
}

LaVariant RequireLaVariant(const std::string& algorithm) {
  const std::optional<LaVariant> variant = LaVariantByName(algorithm);
  if (!variant) {
    throw UsageError("--algorithm: the networked system runs the learning-automata algorithms "
                     "(basic, stigmergy, entropy, proposed); got '" + algorithm + "'");
  }
  return *variant;
}

}  // namespace

std::vector<std::uint8_t> EncodeGame(const MarkovGame& game) {
  const auto* grid = dynamic_cast<const GridGame*>(&game);
  if (grid != nullptr && CountStateActionTuples(game) > kMaxTabularTuples) {
    return Bytes(kGridPayloadMagic + FormatGridLayout(grid->spec()));
  }
  return Bytes(DeterministicBytes(ToDefinition(game)));
}

namespace {

// The games this process encoded or decoded last, with their bytes and hash:
// every role of a run decodes the same GameSpec, and MakeRunSpec encodes the
// game it was given again; a simulator (common/sim) does both for every role
// of every schedule. Games are immutable, so sharing one is safe.
struct CodedGame {
  GamePtr game;
  std::shared_ptr<const std::vector<std::uint8_t>> bytes;  // shared by every RunSpec of the game
  std::string hash;
};

class GameCodeCache {
 public:
  std::shared_ptr<const CodedGame> by_game(const MarkovGame* game) {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& c : coded_) {
      if (c->game.get() == game) return c;
    }
    return nullptr;
  }
  std::shared_ptr<const CodedGame> by_bytes(const std::vector<std::uint8_t>& bytes) {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& c : coded_) {
      if (*c->bytes == bytes) return c;
    }
    return nullptr;
  }
  void add(std::shared_ptr<const CodedGame> coded) {
    std::lock_guard<std::mutex> lock(mutex_);
    coded_.push_front(std::move(coded));
    if (coded_.size() > kKept) coded_.pop_back();
  }

 private:
  static constexpr std::size_t kKept = 4;
  std::mutex mutex_;
  std::deque<std::shared_ptr<const CodedGame>> coded_;
};

GameCodeCache& Codes() {
  static GameCodeCache cache;
  return cache;
}

}  // namespace

GamePtr DecodeGame(const std::vector<std::uint8_t>& bytes) {
  const std::string text(bytes.begin(), bytes.end());
  const std::string magic = kGridPayloadMagic;
  if (text.rfind(magic, 0) == 0) {
    return std::make_shared<const GridGame>(ParseGridLayout(text.substr(magic.size())));
  }
  proto::MarkovGameDef def;
  if (!def.ParseFromString(text)) {
    throw UsageError("GameSpec.game_definition is not a serialized MarkovGameDef");
  }
  return GameFromDefinition(def, "GameSpec.game_definition");
}

std::string PayloadHash(const std::vector<std::uint8_t>& bytes) {
  return Sha256Hex(std::string(bytes.begin(), bytes.end()));
}

RunSpec MakeRunSpec(GamePtr game, const RunConfig& config, std::uint64_t seed, RunMode mode,
                    std::uint64_t run_id, int partitions) {
  LAMAS_CHECK(game != nullptr, "a run needs a game");
  if (partitions < 1 || partitions > kMaxPartitions) {
    throw UsageError("--stores must be 1.." + std::to_string(kMaxPartitions) + "; got " + std::to_string(partitions));
  }
  RunSpec spec;
  spec.partitions = partitions;
  spec.variant = RequireLaVariant(config.algorithm);
  if (config.normalization == Normalization::kCumulative) {
    throw UsageError("--reward-normalization cumulative is not supported by the networked system "
                     "(its reward history is shared by every actor); use 'immediate' or lamas train");
  }
  if (config.dummy_mode == DummyMode::kWalking && spec.variant.use_dummies) {
    throw UsageError("--dummy-mode walking is not supported by the networked system "
                     "(dummy positions do not travel on the wire); use 'anchored' or lamas train");
  }
  if (config.max_steps < 1) throw ParameterError("max_steps", "must be >= 1, got " + std::to_string(config.max_steps));
  if (config.episodes < 1) throw ParameterError("episodes", "must be >= 1, got " + std::to_string(config.episodes));
  spec.la_params = LaParamsFromConfig(config, spec.variant, *game);  // validates a, b and K
  spec.game = std::move(game);
  spec.config = config;
  spec.seed = seed;
  spec.run_id = run_id;
  spec.mode = mode;
  std::shared_ptr<const CodedGame> coded = Codes().by_game(spec.game.get());
  if (coded == nullptr) {
    std::vector<std::uint8_t> bytes = EncodeGame(*spec.game);
    std::string hash = PayloadHash(bytes);
    coded = std::make_shared<const CodedGame>(CodedGame{
        spec.game, std::make_shared<const std::vector<std::uint8_t>>(std::move(bytes)), std::move(hash)});
    Codes().add(coded);
  }
  spec.game_bytes = coded->bytes;
  spec.game_hash = coded->hash;
  FillDerived(spec);
  return spec;
}

wire::GameSpec ToGameSpec(const RunSpec& spec) {
  wire::GameSpec out;
  out.protocol_version(wire::WIRE_PROTOCOL_VERSION);
  out.run_id(spec.run_id);
  out.game_hash(spec.game_hash);
  out.game_name(spec.game->name().substr(0, 128));
  out.num_agents(static_cast<std::uint32_t>(spec.game->num_agents()));
  out.game_definition(*spec.game_bytes);
  for (const auto& [name, value] : ToParameters(spec.config)) {
    wire::RunParameter p;
    p.name(name);
    p.value(value);
    out.parameters().push_back(std::move(p));
  }
  out.seed(spec.seed);
  out.mode(spec.mode == RunMode::kLockstep ? wire::RUN_MODE_LOCKSTEP : wire::RUN_MODE_ASYNC);
  out.total_automata(spec.total_automata);
  out.shard_size(spec.shard_size);
  out.partitions(static_cast<std::uint32_t>(spec.partitions));
  return out;
}

RunConfig ConfigOfGameSpec(const wire::GameSpec& in) {
  ConfigParameters parameters;
  for (const wire::RunParameter& p : in.parameters()) parameters.emplace_back(p.name(), p.value());
  return FromParameters(parameters, "GameSpec of run " + std::to_string(in.run_id()));
}

RunSpec FromGameSpec(const wire::GameSpec& in, const std::string& expect_game_hash) {
  if (in.protocol_version() != wire::WIRE_PROTOCOL_VERSION) {
    throw UsageError("GameSpec: protocol version " + std::to_string(in.protocol_version()) +
                     " of run " + std::to_string(in.run_id()) + " does not match this build's " +
                     std::to_string(wire::WIRE_PROTOCOL_VERSION));
  }
  const std::shared_ptr<const CodedGame> known = Codes().by_bytes(in.game_definition());
  const std::string hash = known != nullptr ? known->hash : PayloadHash(in.game_definition());
  if (hash != in.game_hash()) {
    throw UsageError("GameSpec: game_hash " + in.game_hash().to_string() + " is not the SHA-256 of the game "
                     "definition (" + hash + ")");
  }
  if (!expect_game_hash.empty() && expect_game_hash != hash) {
    throw UsageError("GameSpec: run " + std::to_string(in.run_id()) + " plays game '" +
                     in.game_name().to_string() + "' with hash " + hash + ", not the expected " +
                     expect_game_hash);
  }
  const RunConfig config = ConfigOfGameSpec(in);
  const RunMode mode = in.mode() == wire::RUN_MODE_LOCKSTEP ? RunMode::kLockstep : RunMode::kAsync;
  GamePtr game = known != nullptr ? known->game : DecodeGame(in.game_definition());
  if (known == nullptr) {
    Codes().add(std::make_shared<const CodedGame>(
        CodedGame{game, std::make_shared<const std::vector<std::uint8_t>>(in.game_definition()), hash}));
  }
  if (in.partitions() < 1 || in.partitions() > static_cast<std::uint32_t>(kMaxPartitions)) {
    throw UsageError("GameSpec: partitions " + std::to_string(in.partitions()) + " is not 1.." +
                     std::to_string(kMaxPartitions));
  }
  RunSpec spec = MakeRunSpec(std::move(game), config, in.seed(), mode, in.run_id(), static_cast<int>(in.partitions()));
  if (spec.total_automata != in.total_automata() || spec.shard_size != in.shard_size() ||
      static_cast<std::uint32_t>(spec.game->num_agents()) != in.num_agents()) {
    throw UsageError("GameSpec: total_automata, shard_size or num_agents disagree with the game");
  }
  return spec;
}

void WriteRunConfig(const RunConfig& config, proto::StoreCheckpoint& checkpoint) {
  checkpoint.clear_config();
  for (const auto& [name, value] : ToParameters(config)) {
    proto::RunParameter* p = checkpoint.add_config();
    p->set_name(name);
    p->set_value(value);
  }
}

std::string RefuseRunConfig(const proto::StoreCheckpoint& checkpoint, const RunConfig& config) {
  ConfigParameters parameters;
  for (const proto::RunParameter& p : checkpoint.config()) parameters.emplace_back(p.name(), p.value());
  RunConfig held;
  try {
    held = FromParameters(parameters, "its run configuration");
  } catch (const UsageError& e) {
    return e.what();
  }
  const std::string field = FirstDifference(held, config);
  if (field.empty()) return "";
  return "it holds another run configuration: --" + field + " " + FindConfigField(field)->get(held) +
         ", not " + FindConfigField(field)->get(config);
}

std::uint64_t FreshRunId() {
  const auto now = std::chrono::system_clock::now().time_since_epoch().count();
  const std::uint64_t id = Mix64(static_cast<std::uint64_t>(now) ^
                                 (static_cast<std::uint64_t>(::getpid()) << 40));
  return id == 0 ? 1 : id;
}

const char* ModeName(RunMode mode) { return mode == RunMode::kLockstep ? "lockstep" : "async"; }

RunMode ParseMode(const std::string& value, const std::string& flag) {
  if (value == "lockstep") return RunMode::kLockstep;
  if (value == "async") return RunMode::kAsync;
  throw UsageError(flag + " must be lockstep or async; got '" + value + "'");
}


}  // namespace lamas::protocol
