#include "common/dds/qos.hpp"

#include <algorithm>
#include <array>
#include <cstdint>

#include "common/core/error.hpp"
#include "common/protocol/report_history.hpp"

namespace lamas::dds {
namespace {

namespace fdds = eprosima::fastdds::dds;

using std::chrono::milliseconds;

constexpr TopicPolicy kState{.durable = true};
// Deep enough that a store busy applying a flood of batches keeps every step.
constexpr TopicPolicy kStream{.depth = 1024, .max_samples_per_instance = 1024};

// Indexed by TopicKind.
constexpr std::array<TopicPolicy, static_cast<std::size_t>(TopicKind::kBench) + 1> kPolicies = {{
    /*kGameSpec=*/kState,
    /*kTick=*/kStream,
    /*kAction=*/{.keyed = true, .depth = 16, .max_instances = 64, .max_samples_per_instance = 16},
    /*kTransition=*/kStream,
    /*kReinforcement=*/
    {.keyed = true,
     .keep_all = true,
     .max_instances = 1024,
     .max_samples_per_instance = 64,
     .writer_max_instances = 1},
    /*kShard=*/{.keyed = true, .durable = true, .max_instances = 8192},
    /*kStoreStats=*/{.keyed = true, .durable = true, .max_instances = 256},  // one per store partition
    /*kWalkerHeartbeat=*/
    {.keyed = true, .reliable = false, .max_instances = 1024, .liveliness_lease = milliseconds(1000)},
    /*kWalkerAssignment=*/{.keyed = true, .durable = true, .max_instances = 1024},
    /*kEpisodeReport=*/
    {.durable = true,
     .depth = protocol::kEpisodeReportHistory,
     .max_samples_per_instance = protocol::kEpisodeReportHistory},
    /*kBench=*/{.keep_all = true, .max_samples_per_instance = 256},
}};

// Finite, consistent limits: max_samples = instances x per-instance.
template <class Qos>
void ApplyLimits(int instances, int per_instance, Qos& qos) {
  auto& limits = qos.resource_limits();
  limits.max_instances = instances;
  limits.max_samples_per_instance = per_instance;
  limits.max_samples = instances * per_instance;
  limits.allocated_samples = std::min(limits.max_samples, 100);
}

// The policies both endpoint kinds share; the field names match on
// DataWriterQos and DataReaderQos.
template <class Qos>
void ApplyCommon(const TopicPolicy& p, Qos& qos) {
  LAMAS_CHECK(p.max_instances >= 1 && p.max_samples_per_instance >= 1, "positive limits");
  LAMAS_CHECK(p.keyed || p.max_instances == 1, "an unkeyed topic has one instance");
  LAMAS_CHECK(p.keep_all || p.depth <= p.max_samples_per_instance, "depth within limits");
  qos.reliability().kind = p.reliable ? fdds::RELIABLE_RELIABILITY_QOS : fdds::BEST_EFFORT_RELIABILITY_QOS;
  qos.durability().kind = p.durable ? fdds::TRANSIENT_LOCAL_DURABILITY_QOS : fdds::VOLATILE_DURABILITY_QOS;
  qos.history().kind = p.keep_all ? fdds::KEEP_ALL_HISTORY_QOS : fdds::KEEP_LAST_HISTORY_QOS;
  qos.history().depth = p.keep_all ? p.max_samples_per_instance : p.depth;
  ApplyLimits(p.max_instances, p.max_samples_per_instance, qos);
  if (p.liveliness_lease.count() > 0) {
    qos.liveliness().kind = fdds::AUTOMATIC_LIVELINESS_QOS;
    qos.liveliness().lease_duration = ToDuration(p.liveliness_lease);
    qos.liveliness().announcement_period = ToDuration(p.liveliness_lease / 4);
  }
  qos.data_sharing().off();
}

}  // namespace

eprosima::fastrtps::Duration_t ToDuration(std::chrono::nanoseconds span) {
  const auto ns = std::max<std::chrono::nanoseconds::rep>(span.count(), 0);
  return eprosima::fastrtps::Duration_t(static_cast<std::int32_t>(ns / 1000000000),
                                        static_cast<std::uint32_t>(ns % 1000000000));
}

const TopicPolicy& PolicyFor(TopicKind kind) {
  const auto index = static_cast<std::size_t>(kind);
  LAMAS_CHECK(index < kPolicies.size(), "known topic kind");
  return kPolicies[index];
}

fdds::DataWriterQos WriterQos(const TopicPolicy& policy) {
  fdds::DataWriterQos qos;
  ApplyCommon(policy, qos);
  if (policy.writer_max_instances > 0) {
    // A full writer history piggybacks a heartbeat on every write, so the
    // reader acks at once; a per-instance limit alone would wait for the
    // periodic heartbeat (at most depth samples per period).
    ApplyLimits(policy.writer_max_instances, policy.max_samples_per_instance, qos);
  }
  qos.reliability().max_blocking_time = ToDuration(kMaxBlocking);
  qos.reliable_writer_qos().times.heartbeatPeriod = ToDuration(kHeartbeatPeriod);
  // Only a keep-all writer needs a heartbeat with its writes (its history
  // fills, and it waits for the acknowledgement). Anywhere else each one made
  // every reader answer with an ACKNACK: 4.2 of a lockstep step's 25.7
  // datagrams, and their wake-ups (docs/dds-figures.md, 22 Dec); the periodic
  // heartbeat still asks for acknowledgements and repairs every 20 ms.
  qos.reliable_writer_qos().disable_heartbeat_piggyback = !policy.keep_all;
  return qos;
}

fdds::DataReaderQos ReaderQos(const TopicPolicy& policy) {
  fdds::DataReaderQos qos;
  ApplyCommon(policy, qos);
  // Answer a heartbeat at once (default 5 ms): a writer blocked on a full
  // keep-all history waits for exactly this acknowledgement.
  qos.reliable_reader_qos().times.heartbeatResponseDelay = ToDuration(kHeartbeatResponseDelay);
  return qos;
}

}  // namespace lamas::dds
