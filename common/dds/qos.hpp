// File: qos.hpp
// The one table of endpoint QoS per topic kind (participant and transport
// settings live in the XML profiles of deploy/profiles/). The rules:
//
//   | kind             | reliability | durability      | history       | instances x per-instance |
//   |------------------|-------------|-----------------|---------------|--------------------------|
//   | GameSpec         | reliable    | transient-local | keep-last 1   | 1 x 1                    |
//   | Tick, Transition | reliable    | volatile        | keep-last 1024| 1 x 1024                 |
//   | Action           | reliable    | volatile        | keep-last 16  | 64 x 16                  |
//   | Reinforcement    | reliable    | volatile        | keep-all      | 1024 x 64 (writer 1 x 64)|
//   | AutomatonShard   | reliable    | transient-local | keep-last 1   | 8192 x 1                 |
//   | StoreStats       | reliable    | transient-local | keep-last 1   | 256 x 1 (one a partition)|
//   | WalkerHeartbeat  | best-effort | volatile        | keep-last 1   | 1024 x 1, liveliness 1 s |
//   | WalkerAssignment | reliable    | transient-local | keep-last 1   | 1024 x 1                 |
//   | EpisodeReport    | reliable    | transient-local | keep-last 256 | 1 x 256                  |
//   | Bench            | reliable    | volatile        | keep-all      | 1 x 256                  |
//   Only the keep-all writers piggyback heartbeats on their writes.
//
// Why: Fast DDS 2.9.1 defaults to max_instances = 10, which silently caps any
// keyed topic, so every kind sets finite, consistent limits (max_samples =
// instances x per-instance). Data-sharing is off everywhere (crash in 2.9.1).
// Keep-all on reinforcements turns a slow store into back-pressure (write()
// blocks up to kMaxBlocking) instead of silent loss; a reinforcement writer
// publishes ONE source (its history holds one instance: when it is full each
// write carries a heartbeat and the store acks at once; measured with
// lamas-dds-bench, 1-reinforcement batches went from ~640/s to ~25-35k/s); no
// other writer piggybacks heartbeats (each made every reader ack). State
// topics are keep-last 1 because only the newest value matters. Reliable
// writers heartbeat every 20 ms while samples are unacknowledged (nothing when
// idle) and readers answer at once, so repairs and keep-all back-pressure
// resolve in milliseconds, not Fast DDS's default 3 s / 5 ms.
//
//   auto* writer = publisher->create_datawriter(topic, WriterQos(TopicKind::kShard));
#pragma once

#include <chrono>

#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

#include "common/dds/topics.hpp"

namespace lamas::dds {

struct TopicPolicy {
  bool keyed = false;
  bool reliable = true;
  bool durable = false;   // transient-local: late joiners get the last samples
  bool keep_all = false;  // otherwise keep-last `depth` per instance
  int depth = 1;
  int max_instances = 1;
  int max_samples_per_instance = 1;
  std::chrono::milliseconds liveliness_lease{0};  // 0 = infinite
  // Writers that publish fewer instances than readers hold (0 = max_instances).
  int writer_max_instances = 0;
};

inline constexpr std::chrono::milliseconds kHeartbeatPeriod{20};
inline constexpr std::chrono::milliseconds kHeartbeatResponseDelay{0};
inline constexpr std::chrono::milliseconds kMaxBlocking{500};

const TopicPolicy& PolicyFor(TopicKind kind);

// A std::chrono span as a DDS duration (negative spans become 0).
eprosima::fastrtps::Duration_t ToDuration(std::chrono::nanoseconds span);

eprosima::fastdds::dds::DataWriterQos WriterQos(const TopicPolicy& policy);
eprosima::fastdds::dds::DataReaderQos ReaderQos(const TopicPolicy& policy);
inline eprosima::fastdds::dds::DataWriterQos WriterQos(TopicKind kind) {
  return WriterQos(PolicyFor(kind));
}
inline eprosima::fastdds::dds::DataReaderQos ReaderQos(TopicKind kind) {
  return ReaderQos(PolicyFor(kind));
}

}  // namespace lamas::dds
