// File: topics.hpp
// The one place that names the DDS topics of lamas (design.md section 2) and
// ties each wire type of idl/lamas_wire.idl to its topic and QoS kind.
//
//   | topic                     | type               | writer -> readers              |
//   |---------------------------|--------------------|--------------------------------|
//   | lamas/game_spec           | GameSpec           | referee -> all (durable)       |
//   | lamas/tick                | Tick               | referee -> all                 |
//   | lamas/action              | AgentAction        | agents -> referee              |
//   | lamas/transition          | Transition         | referee -> agents, store,      |
//   |                           | (+ the next Tick)  | walkers (role.hpp)             |
//   | lamas/reinforcement       | ReinforcementBatch | agents, walkers -> store (0)   |
//   | lamas/reinforcement/P     | ReinforcementBatch | ... -> store partition P > 0   |
//   | lamas/automaton_shard     | AutomatonShard     | store -> all (durable)         |
//   | lamas/store_stats         | StoreStats         | stores -> monitor, stores      |
//   | lamas/walker_heartbeat    | WalkerHeartbeat    | walkers -> assigner            |
//   | lamas/walker_assignment   | WalkerAssignment   | assigner -> walkers (durable)  |
//   | lamas/episode_report      | EpisodeReport      | referee -> monitor             |
//
//   lamas::dds::Topic<lamas::wire::Tick> ticks(participant);  // name and QoS from here
#pragma once

#include <string>
#include <string_view>

#include "common/dds/batch_type.hpp"
#include "lamas_benchPubSubTypes.h"
#include "lamas_wirePubSubTypes.h"

namespace lamas::dds {

enum class TopicKind {
  kGameSpec,
  kTick,
  kAction,
  kTransition,
  kReinforcement,
  kShard,
  kStoreStats,
  kWalkerHeartbeat,
  kWalkerAssignment,
  kEpisodeReport,
  kBench,  // lamas-dds-bench only
};

inline constexpr std::string_view kGameSpecTopic = "lamas/game_spec";
inline constexpr std::string_view kTickTopic = "lamas/tick";
inline constexpr std::string_view kActionTopic = "lamas/action";
inline constexpr std::string_view kTransitionTopic = "lamas/transition";
inline constexpr std::string_view kReinforcementTopic = "lamas/reinforcement";
inline constexpr std::string_view kShardTopic = "lamas/automaton_shard";
inline constexpr std::string_view kStoreStatsTopic = "lamas/store_stats";
inline constexpr std::string_view kWalkerHeartbeatTopic = "lamas/walker_heartbeat";
inline constexpr std::string_view kWalkerAssignmentTopic = "lamas/walker_assignment";
inline constexpr std::string_view kEpisodeReportTopic = "lamas/episode_report";
// The reinforcement topic of store partition `partition` (common/protocol/
// partition_map.hpp): partition 0, the single store's, keeps the plain name.
inline std::string ReinforcementTopicName(int partition) {
  return partition == 0 ? std::string(kReinforcementTopic)
                        : std::string(kReinforcementTopic) + "/" + std::to_string(partition);
}
// The benchmark's topics (all of type BenchSample).
inline constexpr std::string_view kBenchPingTopic = "lamas/bench/ping";
inline constexpr std::string_view kBenchPongTopic = "lamas/bench/pong";
inline constexpr std::string_view kBenchStreamTopic = "lamas/bench/stream";

// Maps a wire type to its generated TopicDataType, its default topic name and
// its QoS kind. Only the specialisations below exist.
template <class T>
struct TopicTraits;

#define LAMAS_DDS_TOPIC_TRAITS(Type, PubSub, Kind, Name) \
  template <>                                            \
  struct TopicTraits<Type> {                             \
    using PubSubType = PubSub;                           \
    static constexpr TopicKind kKind = Kind;             \
    static constexpr std::string_view kName = Name;      \
  }

LAMAS_DDS_TOPIC_TRAITS(wire::GameSpec, wire::GameSpecPubSubType, TopicKind::kGameSpec, kGameSpecTopic);
LAMAS_DDS_TOPIC_TRAITS(wire::Tick, wire::TickPubSubType, TopicKind::kTick, kTickTopic);
LAMAS_DDS_TOPIC_TRAITS(wire::AgentAction, wire::AgentActionPubSubType, TopicKind::kAction, kActionTopic);
LAMAS_DDS_TOPIC_TRAITS(wire::Transition, wire::TransitionPubSubType, TopicKind::kTransition,
                       kTransitionTopic);
LAMAS_DDS_TOPIC_TRAITS(wire::ReinforcementBatch, ReinforcementBatchType,  // batch_type.hpp
                       TopicKind::kReinforcement, kReinforcementTopic);
LAMAS_DDS_TOPIC_TRAITS(wire::AutomatonShard, wire::AutomatonShardPubSubType, TopicKind::kShard,
                       kShardTopic);
LAMAS_DDS_TOPIC_TRAITS(wire::StoreStats, wire::StoreStatsPubSubType, TopicKind::kStoreStats,
                       kStoreStatsTopic);
LAMAS_DDS_TOPIC_TRAITS(wire::WalkerHeartbeat, wire::WalkerHeartbeatPubSubType,
                       TopicKind::kWalkerHeartbeat, kWalkerHeartbeatTopic);
LAMAS_DDS_TOPIC_TRAITS(wire::WalkerAssignment, wire::WalkerAssignmentPubSubType,
                       TopicKind::kWalkerAssignment, kWalkerAssignmentTopic);
LAMAS_DDS_TOPIC_TRAITS(wire::EpisodeReport, wire::EpisodeReportPubSubType,
                       TopicKind::kEpisodeReport, kEpisodeReportTopic);
LAMAS_DDS_TOPIC_TRAITS(bench::BenchSample, bench::BenchSamplePubSubType, TopicKind::kBench,
                       kBenchStreamTopic);

#undef LAMAS_DDS_TOPIC_TRAITS

}  // namespace lamas::dds
