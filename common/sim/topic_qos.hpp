// File: topic_qos.hpp
// What the simulated network honours of each topic's DDS QoS: the same
// numbers as common/dds/qos.cpp (tests/sim/topic_qos_test.cpp compares the two
// tables), without Fast DDS. And how a payload names its instance on a keyed
// topic (the @key fields of idl/lamas_wire.idl).
//
//   const TopicQos& qos = QosOf(Topic::kShard);   // reliable, durable, keep-last 1
//   const std::uint64_t instance = InstanceOf(payload);
#pragma once

#include <cstdint>
#include <string>

#include "common/protocol/role.hpp"
#include "common/sim/sim_time.hpp"

namespace lamas::sim {

struct TopicQos {
  bool keyed = false;
  bool reliable = true;
  bool durable = false;   // transient-local: a late-joining reader gets the writer's history
  bool keep_all = false;  // otherwise keep-last `depth` per instance
  int depth = 1;
  Time liveliness_lease{0};  // 0: none (the instance never goes NOT_ALIVE by lease)
};

const TopicQos& QosOf(protocol::Topic topic);

// The instance a sample belongs to on its topic (0 on unkeyed topics): a hash
// of the key fields, equal for equal keys.
std::uint64_t InstanceOf(const protocol::Payload& payload);
// The instance's key as text (InstanceGone::key): a walker's id, a source, ...
std::string InstanceKeyText(const protocol::Payload& payload);

// Reliable writers repair a lost sample after a heartbeat period and a NACK
// (kHeartbeatPeriod in common/dds/qos.hpp).
inline constexpr Time kRepairDelay = Ms(20);

}  // namespace lamas::sim
