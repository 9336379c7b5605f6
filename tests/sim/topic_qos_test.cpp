// The simulated network honours the same QoS table as the DDS layer.
#include "common/sim/topic_qos.hpp"

#include <gtest/gtest.h>

#include "common/dds/qos.hpp"

namespace lamas::sim {
namespace {

TEST(SimTopicQos, MatchesTheDdsPoliciesOfEveryTopic) {
  for (int t = 0; t < protocol::kNumTopics; ++t) {
    const TopicQos& sim = QosOf(static_cast<protocol::Topic>(t));
    const dds::TopicPolicy& real = dds::PolicyFor(static_cast<dds::TopicKind>(t));
    SCOPED_TRACE(protocol::TopicName(static_cast<protocol::Topic>(t)));
    EXPECT_EQ(sim.keyed, real.keyed);
    EXPECT_EQ(sim.reliable, real.reliable);
    EXPECT_EQ(sim.durable, real.durable);
    EXPECT_EQ(sim.keep_all, real.keep_all);
    if (!real.keep_all) {
      EXPECT_EQ(sim.depth, real.depth);
    }
    EXPECT_EQ(sim.liveliness_lease, Time(real.liveliness_lease));
  }
}

}  // namespace
}  // namespace lamas::sim
