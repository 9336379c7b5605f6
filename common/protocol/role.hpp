// File: role.hpp
// What every networked role (referee, automata store, real agent, dummy
// walker) is to the world around it: a state machine with no DDS, no thread,
// no clock and no sleep inside (design section 2, "Inside each process").
//
// Inputs are the samples it receives, a few transport events and timer calls,
// each with the node's own time `now`; outputs are Effects, appended in order
// to an Outbox: messages to publish (the topic is the payload's type), the
// store's checkpoint writes, log lines, and the run's final outcome. Who drives
// a role decides what "time" and "the network" are:
//   production   common/net/role_host.hpp: DDS samples in, DDS writes out,
//                steady_clock, files on disk
//   simulation   common/sim/: a seeded network with faults, simulated time,
//                a simulated disk that may lose unsynced writes in a crash
// A role throws UsageError when it refuses its configuration (exit 2, never
// restarted) and RuntimeFailure when the run cannot go on (exit 3, restarted);
// common/core/error.hpp.
//
//   AgentMachine agent(options, spec);
//   Outbox out;
//   agent.start(now, out);
//   agent.on_input(now, Delivery{&payload, writer}, out);
//   if (agent.next_timer() <= now) agent.on_timer(now, out);
//   for (const Effect& e : out.effects) Execute(e);
#pragma once

#include <chrono>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "common/algorithms/learner.hpp"
#include "common/proto/checkpoint.pb.h"
#include "lamas_wire.h"

namespace lamas::protocol {

// A node's clock: time since an arbitrary origin of that node. Nodes' clocks
// need not agree (the simulator gives each an offset and a drift).
using Time = std::chrono::nanoseconds;
inline constexpr Time kNever = Time::max();

// Every sample type of idl/lamas_wire.idl; the alternative's index is its topic.
using Payload = std::variant<wire::GameSpec, wire::Tick, wire::AgentAction, wire::Transition,
                             wire::ReinforcementBatch, wire::AutomatonShard, wire::StoreStats,
                             wire::WalkerHeartbeat, wire::WalkerAssignment, wire::EpisodeReport>;

enum class Topic : std::uint8_t {
  kGameSpec,
  kTick,
  kAction,
  kTransition,
  kReinforcement,
  kShard,
  kStoreStats,
  kHeartbeat,
  kAssignment,
  kEpisodeReport,
};
inline constexpr int kNumTopics = static_cast<int>(std::variant_size_v<Payload>);
inline Topic TopicOf(const Payload& payload) { return static_cast<Topic>(payload.index()); }
const char* TopicName(Topic topic);  // "tick", "shard", ... (for logs and traces)

// The roles of design section 2, and the topics each reads (its DDS readers;
// the simulator subscribes its nodes the same way).
enum class RoleKind : std::uint8_t { kReferee, kStore, kAgent, kWalker, kMonitor };
const char* RoleName(RoleKind kind);  // "referee", "store", "agent", "walker", "monitor"
// `partitions`: the run's store partitions (a partitioned store reads shards too).
std::vector<Topic> TopicsReadBy(RoleKind kind, int partitions = 1);
const std::vector<Topic>& TopicsWrittenBy(RoleKind kind);

// Who wrote a sample: one writer of one process incarnation. A restarted
// process writes with a new id (DDS: a fresh GUID prefix, fresh_identity.hpp).
using WriterId = std::uint64_t;

// A sample received. The payload is the caller's: a role copies what it keeps.
struct Delivery {
  const Payload* payload = nullptr;
  WriterId writer = 0;
};
// A keyed instance whose writer is gone (DDS: the instance turned NOT_ALIVE, its
// writer's liveliness lost or the writer deleted). `key` is the instance's key
// as text (a walker's id on the heartbeat topic).
struct InstanceGone {
  Topic topic;
  std::string key;
};
// How many live writers of `topic` this node is matched with now.
struct WritersMatched {
  Topic topic;
  int writers = 0;
};
// How long the host took to write the samples of `topic` the role's last
// effects published (DDS: serialising them and sending them to every matched
// reader). The store spaces its async publications by it (the simulator
// models that time instead and sends none).
struct WriteCost {
  Topic topic;
  Time spent{};
};
using Input = std::variant<Delivery, InstanceGone, WritersMatched, WriteCost>;

// A durable write of the store: first the finished episodes' records are
// appended to the episode log, then the checkpoint replaces the previous one
// atomically (the old one kept as the backup). `sync`: durable against power
// loss too (fsync of both); without it, against the process's own death only.
// A lockstep store between full checkpoints writes `step` instead: the step's
// record is appended to the step log (common/persistence/step_log.hpp), and
// `checkpoint` is left empty; a full checkpoint empties that log after it.
struct CheckpointWrite {
  std::vector<proto::EpisodeRecord> append;
  proto::StoreCheckpoint checkpoint;
  std::optional<proto::StepRecord> step;
  bool sync = true;
  // The checkpoint this write makes the latest (the step's header when logged).
  const proto::StoreCheckpoint& latest() const { return step ? step->header() : checkpoint; }
};

struct LogLine {
  std::string text;  // one line, without the role's prefix or a newline
};

// The referee's end of the run: what `lamas train --runs 1` would report,
// plus the networked figures, ready for the outputs (summary.json, ...).
struct RunFinished {
  std::vector<EpisodeMetrics> episodes;
  std::vector<std::uint8_t> nash;  // per episode: the greedy policy follows a Nash path
  std::string table_sha256;
  std::string figures_json;        // the "dds" object of summary.json
  double wall_seconds = 0.0;       // from start() to the end, on the referee's clock
};

using Effect = std::variant<Payload, CheckpointWrite, LogLine, RunFinished>;

struct Outbox {
  std::vector<Effect> effects;

  void publish(Payload payload) { effects.emplace_back(std::move(payload)); }
  void log(std::string text) { effects.emplace_back(LogLine{std::move(text)}); }
};

// The referee's Tick(t + 1) rides in Transition(t) when both go out in the
// same effects (wire version 6, Transition.next_tick): each reader of the step
// wakes once, not twice, and the referee sends one sample to each fewer.
// FoldNextTicks folds every Tick of out.effects[from, end) into the last
// earlier Transition there of the step before it and the same run that holds
// no Tick yet; other Ticks stay as they are (an episode's first step, a step
// announced again without its predecessor).
void FoldNextTicks(Outbox& out, std::size_t from = 0);

// What a reader's role takes a delivery as: a Transition carrying a Tick is
// the Transition and then that Tick (from the same writer), anything else
// itself. `handle` is called with each, in that order.
template <class Handle>
void ForEachUnfolded(const Input& input, Handle&& handle) {
  const auto* delivery = std::get_if<Delivery>(&input);
  const auto* transition = delivery != nullptr && delivery->payload != nullptr
                               ? std::get_if<wire::Transition>(delivery->payload)
                               : nullptr;
  handle(input);
  if (transition == nullptr || transition->next_tick().empty()) return;
  const Payload tick(std::in_place_type<wire::Tick>, transition->next_tick().front());
  handle(Input(Delivery{&tick, delivery->writer}));
}

class Role {
 public:
  virtual ~Role() = default;

  // Called once, before any input.
  virtual void start(Time now, Outbox& out) = 0;
  virtual void on_input(Time now, const Input& input, Outbox& out) = 0;
  // Called when now >= next_timer(); a role may be called early or late.
  virtual void on_timer(Time now, Outbox& out) = 0;
  // When the role next wants on_timer (kNever: only inputs wake it). A role
  // with work to do right away (an async walker) answers `now`.
  virtual Time next_timer() const = 0;
  // The role's part of the run is over; the process may exit 0.
  virtual bool finished() const = 0;
};

}  // namespace lamas::protocol
