// A participant never looks like one an earlier process had
// (common/dds/fresh_identity.hpp): its shared-memory port lies above every
// well-known port and differs between participants, its GUID prefix keeps
// Fast DDS's vendor/host/process bytes and draws the rest, and two such
// participants still talk over the loopback profile.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>

#include "common/dds/fresh_identity.hpp"
#include "common/dds/reader.hpp"
#include "common/dds/writer.hpp"
#include "tests/dds/collect.hpp"
#include "tests/dds/support.hpp"

namespace lamas::dds {
namespace {

namespace fdds = eprosima::fastdds::dds;

// The SHM variant of the default profile (loopback.xml has no shared memory).
const std::string kLoopback = std::filesystem::canonical(LAMAS_SOURCE_DIR "/deploy/profiles/loopback-shm.xml");

fdds::DomainParticipantQos LoopbackQos() {
  LoadProfile(ProfileSelection{kLoopback});
  fdds::DomainParticipantQos qos;
  fdds::DomainParticipantFactory::get_instance()->get_participant_qos_from_profile(std::string(kProfileName), qos);
  return qos;
}

TEST(FreshIdentity, LoopbackProfileGetsAnShmPortAboveTheWellKnownOnesAndAFilledInUdpLocator) {
  fdds::DomainParticipantQos qos = LoopbackQos();
  ASSERT_TRUE(UseFreshShmPort(qos));
  int shm = 0, udp = 0;
  for (const auto& locator : qos.wire_protocol().default_unicast_locator_list) {
    if (locator.kind == LOCATOR_KIND_SHM) {
      ++shm;
      EXPECT_GE(locator.port, kFirstFreshShmPort);
    } else if (locator.kind == LOCATOR_KIND_UDPv4) {
      ++udp;
      EXPECT_EQ(locator.port, 0u);  // Fast DDS fills in the well-known port
    }
  }
  EXPECT_EQ(shm, 1);
  EXPECT_EQ(udp, 1);
}

TEST(FreshIdentity, QosWithExplicitLocatorsOrWithoutShmIsLeftAsItIs) {
  fdds::DomainParticipantQos explicit_locators = LoopbackQos();
  eprosima::fastrtps::rtps::Locator_t mine;
  mine.kind = LOCATOR_KIND_UDPv4;
  mine.port = 7777;
  explicit_locators.wire_protocol().default_unicast_locator_list.push_back(mine);
  EXPECT_FALSE(UseFreshShmPort(explicit_locators));
  EXPECT_EQ(explicit_locators.wire_protocol().default_unicast_locator_list.size(), 1u);

  fdds::DomainParticipantQos udp_only;
  udp_only.transport().use_builtin_transports = false;
  EXPECT_FALSE(UseFreshShmPort(udp_only));
}

TEST(FreshIdentity, TheDefaultUdpOnlyProfileHasNoShmPortToDraw) {
  const ProfileSelection udp_only = ResolveProfile();
  LoadProfile(udp_only);
  fdds::DomainParticipantQos qos;
  fdds::DomainParticipantFactory::get_instance()->get_participant_qos_from_profile(udp_only.name, qos);
  EXPECT_FALSE(UseFreshShmPort(qos));
}

TEST(FreshIdentity, ParticipantsShareTheProcessBytesOfTheirPrefixButNotTheRest) {
  const int domain = testing::ProcessDomain();
  Participant a(domain, ProfileSelection{kLoopback});
  Participant b(domain, ProfileSelection{kLoopback});
  const auto& pa = a.native().guid().guidPrefix;
  const auto& pb = b.native().guid().guidPrefix;
  EXPECT_TRUE(std::equal(pa.value, pa.value + 8, pb.value)) << "vendor, host and process bytes";
  EXPECT_FALSE(std::equal(pa.value + 8, pa.value + 12, pb.value + 8)) << "drawn bytes";
}

TEST(FreshIdentity, TwoFreshParticipantsExchangeDurableData) {
  const int domain = testing::ProcessDomain();
  Participant writer_side(domain, ProfileSelection{kLoopback});
  Topic<wire::StoreStats> out_topic(writer_side);
  Writer<wire::StoreStats> writer(out_topic);
  wire::StoreStats stats;
  stats.run_id(42);
  writer.write(stats);

  Participant reader_side(domain, ProfileSelection{kLoopback});
  Topic<wire::StoreStats> in_topic(reader_side);
  Reader<wire::StoreStats> reader(in_topic);
  const auto got = testing::Collect(reader, [](const auto& g) { return !g.empty(); });
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].run_id(), 42u);
}

}  // namespace
}  // namespace lamas::dds
