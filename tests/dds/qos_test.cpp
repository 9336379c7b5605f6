// The QoS table obeys the rules of common/dds/qos.hpp and the consistency
// checks Fast DDS 2.9.1 applies to keyed topics.
#include <gtest/gtest.h>

#include "common/dds/qos.hpp"

namespace lamas::dds {
namespace {

namespace fdds = eprosima::fastdds::dds;

constexpr TopicKind kAllKinds[] = {
    TopicKind::kGameSpec,        TopicKind::kTick,          TopicKind::kAction,
    TopicKind::kTransition,      TopicKind::kReinforcement, TopicKind::kShard,
    TopicKind::kStoreStats,      TopicKind::kWalkerHeartbeat, TopicKind::kWalkerAssignment,
    TopicKind::kEpisodeReport,   TopicKind::kBench};

TEST(Qos, EveryKindHasConsistentFiniteResourceLimitsAndNoDataSharing) {
  for (const TopicKind kind : kAllKinds) {
    const auto qos = ReaderQos(kind);
    const auto& limits = qos.resource_limits();
    SCOPED_TRACE(static_cast<int>(kind));
    EXPECT_GT(limits.max_instances, 0);
    EXPECT_GT(limits.max_samples_per_instance, 0);
    EXPECT_GE(limits.max_samples, limits.max_instances * limits.max_samples_per_instance);
    EXPECT_LE(limits.allocated_samples, limits.max_samples);
    EXPECT_LE(qos.history().depth, limits.max_samples_per_instance);
    EXPECT_EQ(qos.data_sharing().kind(), fdds::OFF);
    EXPECT_EQ(WriterQos(kind).data_sharing().kind(), fdds::OFF);
  }
}

TEST(Qos, StateTopicsAreReliableTransientLocalKeepLastOne) {
  for (const TopicKind kind : {TopicKind::kGameSpec, TopicKind::kShard, TopicKind::kWalkerAssignment}) {
    const auto qos = WriterQos(kind);
    SCOPED_TRACE(static_cast<int>(kind));
    EXPECT_EQ(qos.reliability().kind, fdds::RELIABLE_RELIABILITY_QOS);
    EXPECT_EQ(qos.durability().kind, fdds::TRANSIENT_LOCAL_DURABILITY_QOS);
    EXPECT_EQ(qos.history().kind, fdds::KEEP_LAST_HISTORY_QOS);
    EXPECT_EQ(qos.history().depth, 1);
  }
}

TEST(Qos, KeyedKindsLiftTheDefaultTenInstanceLimit) {
  EXPECT_GE(ReaderQos(TopicKind::kShard).resource_limits().max_instances, 8192);
  EXPECT_GE(ReaderQos(TopicKind::kReinforcement).resource_limits().max_instances, 1024);
  EXPECT_GE(ReaderQos(TopicKind::kWalkerAssignment).resource_limits().max_instances, 1024);
}

TEST(Qos, HeartbeatWritersOfferAOneSecondAutomaticLivelinessLease) {
  const auto qos = WriterQos(TopicKind::kWalkerHeartbeat);
  EXPECT_EQ(qos.liveliness().kind, fdds::AUTOMATIC_LIVELINESS_QOS);
  EXPECT_EQ(qos.liveliness().lease_duration, eprosima::fastrtps::Duration_t(1, 0));
  EXPECT_LT(qos.liveliness().announcement_period, qos.liveliness().lease_duration);
}

TEST(Qos, ReinforcementsKeepAllSoASlowStoreMeansBackPressureNotLoss) {
  const auto qos = WriterQos(TopicKind::kReinforcement);
  EXPECT_EQ(qos.history().kind, fdds::KEEP_ALL_HISTORY_QOS);
  EXPECT_EQ(qos.reliability().kind, fdds::RELIABLE_RELIABILITY_QOS);
}

TEST(Qos, OnlyKeepAllWritersPiggybackHeartbeatsSoOtherReadersDoNotAckEveryWrite) {
  int keep_all = 0;
  for (const TopicKind kind : kAllKinds) {
    const auto qos = WriterQos(kind);
    SCOPED_TRACE(static_cast<int>(kind));
    const bool all = qos.history().kind == fdds::KEEP_ALL_HISTORY_QOS;
    keep_all += all ? 1 : 0;
    EXPECT_EQ(qos.reliable_writer_qos().disable_heartbeat_piggyback, !all);
    // The periodic heartbeat still asks for acknowledgements and repairs.
    EXPECT_EQ(qos.reliable_writer_qos().times.heartbeatPeriod, ToDuration(kHeartbeatPeriod));
  }
  EXPECT_EQ(keep_all, 2);  // reinforcements and the benchmark's streams
}

}  // namespace
}  // namespace lamas::dds
