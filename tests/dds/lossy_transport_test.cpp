// The loss profile (deploy/profiles/lossy-10.xml, common/dds/lossy_transport.hpp):
// its UDPv4 transport becomes Fast DDS's test transport dropping the asked
// percentage, and the port-less initial peer is written out for every
// participant id of the profile's range, because the test transport keeps only
// ids 0..3 of it. Without that, two processes beyond the fourth on a host
// never discovered each other: one start in three of a lossy `lamas launch`
// (six roles) stalled at step 0.
#include <gtest/gtest.h>

#include <fastdds/rtps/attributes/PropertyPolicy.h>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/test_UDPv4TransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>

#include <list>
#include <set>

#include "common/dds/dds_error.hpp"
#include "common/dds/lossy_transport.hpp"
#include "tests/dds/collect.hpp"
#include "tests/dds/support.hpp"

namespace lamas::dds {
namespace {

constexpr int kDomain = 17;
constexpr std::uint32_t kPeerRange = 32;  // lossy-10.xml's maxInitialPeersRange

namespace fdds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastdds::rtps;
using eprosima::fastrtps::rtps::IPLocator;
using eprosima::fastrtps::rtps::Locator_t;

Locator_t Loopback(std::uint32_t port) {
  Locator_t locator;
  locator.kind = LOCATOR_KIND_UDPv4;
  IPLocator::setIPv4(locator, 127, 0, 0, 1);
  locator.port = port;
  return locator;
}

// What lossy-10.xml holds: one UDPv4 transport, a port-less loopback peer.
fdds::DomainParticipantQos LossyQos(const std::string& percent) {
  fdds::DomainParticipantQos qos;
  auto udp = std::make_shared<rtps::UDPv4TransportDescriptor>();
  udp->interfaceWhiteList.push_back("127.0.0.1");
  udp->maxInitialPeersRange = kPeerRange;
  qos.transport().use_builtin_transports = false;
  qos.transport().user_transports.push_back(udp);
  qos.properties().properties().emplace_back(std::string(kLossPercentProperty), percent);
  qos.wire_protocol().builtin.initialPeersList.push_back(Loopback(0));
  return qos;
}

// The share of `calls` messages `filter` drops.
double DroppedShare(const rtps::test_UDPv4TransportDescriptor::filter& filter, int calls) {
  eprosima::fastrtps::rtps::CDRMessage_t message(64);
  int dropped = 0;
  for (int i = 0; i < calls; ++i) dropped += filter(message) ? 1 : 0;
  return static_cast<double>(dropped) / calls;
}

std::shared_ptr<rtps::test_UDPv4TransportDescriptor> LossyDescriptor(const std::string& percent) {
  fdds::DomainParticipantQos qos = LossyQos(percent);
  UseLossyTransportIfAsked(kDomain, qos);
  EXPECT_EQ(qos.transport().user_transports.size(), 1u);
  return std::dynamic_pointer_cast<rtps::test_UDPv4TransportDescriptor>(qos.transport().user_transports.at(0));
}

TEST(LossyTransport, TheUdpTransportBecomesATestTransportWithTheProfilesWhitelist) {
  fdds::DomainParticipantQos qos = LossyQos("10");
  ASSERT_EQ(UseLossyTransportIfAsked(kDomain, qos), 10);
  const auto lossy = LossyDescriptor("10");
  ASSERT_NE(lossy, nullptr);
  EXPECT_EQ(lossy->interfaceWhiteList, std::vector<std::string>{"127.0.0.1"});
  EXPECT_FALSE(lossy->dropParticipantBuiltinTopicData);
  EXPECT_FALSE(lossy->dropPublicationBuiltinTopicData);
  EXPECT_FALSE(lossy->dropSubscriptionBuiltinTopicData);
}

// Binomial: 200,000 draws at 10% give 20,000 +- 134 (one standard
// deviation); the bounds are 7 deviations wide, so a working filter fails
// them with probability < 1e-11.
TEST(LossyTransport, DataHeartbeatsAndAcknacksAreEachDroppedAtRandomWithThePercentage) {
  const auto lossy = LossyDescriptor("10");
  ASSERT_NE(lossy, nullptr);
  EXPECT_EQ(lossy->dropDataMessagesPercentage, 0);  // not the every-tenth accumulator
  EXPECT_EQ(lossy->dropHeartbeatMessagesPercentage, 0);
  EXPECT_EQ(lossy->dropAckNackMessagesPercentage, 0);
  for (const auto* filter : {&lossy->drop_data_messages_filter_, &lossy->drop_heartbeat_messages_filter_,
                             &lossy->drop_ack_nack_messages_filter_}) {
    EXPECT_NEAR(DroppedShare(*filter, 200000), 0.10, 7 * 0.00067);
  }
  EXPECT_EQ(DroppedShare(lossy->drop_gap_messages_filter_, 1000), 0.0);  // gaps are not lost
}

TEST(LossyTransport, ZeroPercentDropsNothingAndAHundredDropsEverything) {
  EXPECT_EQ(DroppedShare(LossyDescriptor("0")->drop_data_messages_filter_, 10000), 0.0);
  EXPECT_EQ(DroppedShare(LossyDescriptor("100")->drop_ack_nack_messages_filter_, 10000), 1.0);
}

TEST(LossyTransport, APortlessPeerBecomesOnePeerForEachParticipantIdOfTheProfilesRange) {
  fdds::DomainParticipantQos qos = LossyQos("10");
  qos.wire_protocol().builtin.initialPeersList.push_back(Loopback(7777));  // a port given stays as it is
  UseLossyTransportIfAsked(kDomain, qos);
  std::set<std::uint32_t> ports;
  for (const Locator_t& peer : qos.wire_protocol().builtin.initialPeersList) {
    EXPECT_EQ(IPLocator::toIPv4string(peer), "127.0.0.1");
    ports.insert(peer.port);
  }
  std::set<std::uint32_t> expected = {7777};
  for (std::uint32_t id = 0; id < kPeerRange; ++id) {
    expected.insert(qos.wire_protocol().port.getUnicastPort(kDomain, id));
  }
  EXPECT_EQ(ports, expected);
  EXPECT_EQ(qos.wire_protocol().builtin.initialPeersList.size(), kPeerRange + 1);
}

TEST(LossyTransport, AProfileWithoutTheLossPropertyIsLeftAsItIs) {
  fdds::DomainParticipantQos qos = LossyQos("10");
  qos.properties().properties().clear();
  const fdds::DomainParticipantQos before = qos;
  EXPECT_EQ(UseLossyTransportIfAsked(kDomain, qos), 0);
  EXPECT_EQ(qos, before);
}

TEST(LossyTransport, APercentageOutside0To100IsRefused) {
  for (const char* bad : {"-1", "101", "10%", "ten"}) {
    fdds::DomainParticipantQos qos = LossyQos(bad);
    EXPECT_THROW(UseLossyTransportIfAsked(kDomain, qos), DdsError) << bad;
  }
}

// Six processes on lossy-10.xml, as `lamas launch` starts six roles: the
// first four take participant ids 0..3, and the fifth and sixth, which only
// the written-out peers let meet, exchange durable shards.
TEST(LossyProfile, TheFifthAndSixthProcessOnAHostDiscoverEachOther) {
  const std::vector<std::string> env = {"LAMAS_DDS_PROFILE=" LAMAS_SOURCE_DIR "/deploy/profiles/lossy-10.xml"};
  const std::string domain = std::to_string(testing::ProcessDomain());
  std::list<testing::ChildProcess> fillers;
  for (int i = 0; i < 4; ++i) {
    fillers.emplace_back(LAMAS_DDS_TEST_PEER, std::vector<std::string>{"heartbeat", domain, "w" + std::to_string(i)},
                         env);
    ASSERT_EQ(fillers.back().read_line(testing::kDeadline), "ready");
  }
  testing::ChildProcess writer(LAMAS_DDS_TEST_PEER, {"shard-writer", domain, "12"}, env);
  ASSERT_EQ(writer.read_line(testing::kDeadline), "ready");
  testing::ChildProcess reader(LAMAS_DDS_TEST_PEER, {"shard-reader", domain, "12"}, env);

  EXPECT_EQ(reader.read_line(testing::kDeadline), "got 12");
}

}  // namespace
}  // namespace lamas::dds
