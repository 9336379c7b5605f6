// The default profile keeps DDS on loopback (design.md section 3): every UDP
// socket a loopback participant opens is bound to 127.0.0.1, so nothing can
// listen for (or join) multicast, and UDP carries the local user data too
// (loopback-shm.xml adds shared memory).
#include <gtest/gtest.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <set>
#include <sstream>

#include "common/dds/reader.hpp"
#include "common/dds/writer.hpp"
#include "tests/dds/collect.hpp"
#include "tests/dds/support.hpp"

namespace lamas::dds {
namespace {

using testing::OwnUdpSockets;
using testing::UdpSocket;

std::vector<UdpSocket> NotOnLoopback(const std::vector<UdpSocket>& sockets) {
  std::vector<UdpSocket> off;
  std::copy_if(sockets.begin(), sockets.end(), std::back_inserter(off),
               [](const UdpSocket& s) { return s.local_address != "127.0.0.1"; });
  return off;
}

std::string Describe(const std::vector<UdpSocket>& sockets) {
  std::ostringstream out;
  for (const auto& s : sockets) out << s.local_address << ":" << s.local_port << " ";
  return out.str();
}

// The check itself can fail: a socket bound to the wildcard address is seen.
TEST(LoopbackProfile, TheSocketCheckSeesAWildcardBoundSocket) {
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  ASSERT_GE(fd, 0);
  sockaddr_in any{};
  any.sin_family = AF_INET;
  any.sin_addr.s_addr = htonl(INADDR_ANY);
  ASSERT_EQ(::bind(fd, reinterpret_cast<sockaddr*>(&any), sizeof(any)), 0);
  const auto off = NotOnLoopback(OwnUdpSockets());
  ::close(fd);
  ASSERT_EQ(off.size(), 1u);
  EXPECT_EQ(off[0].local_address, "0.0.0.0");
}

TEST(LoopbackProfile, ParticipantsOpenUdpSocketsOnlyOn127001) {
  ASSERT_TRUE(NotOnLoopback(OwnUdpSockets()).empty()) << "before: " << Describe(OwnUdpSockets());
  Participant a(testing::ProcessDomain());
  Participant b(testing::ProcessDomain());
  Topic<wire::Tick> topic_a(a);
  Topic<wire::Tick> topic_b(b);
  Writer<wire::Tick> writer(topic_a);
  Reader<wire::Tick> reader(topic_b);
  ASSERT_TRUE(writer.wait_for_readers(1, testing::kDeadline));  // discovery ran over UDP
  ASSERT_TRUE(writer.write(wire::Tick()));
  ASSERT_EQ(testing::Collect(reader, [](const auto& g) { return !g.empty(); }).size(), 1u);

  const auto sockets = OwnUdpSockets();
  EXPECT_FALSE(sockets.empty());
  EXPECT_TRUE(NotOnLoopback(sockets).empty()) << Describe(sockets);
}

// Exchanges one Tick between two participants of `profile` and returns the
// /dev/shm files this process mapped meanwhile.
std::set<std::string> ShmFilesOfAnExchange(const ProfileSelection& profile) {
  Participant a(testing::ProcessDomain(), profile);
  Participant b(testing::ProcessDomain(), profile);
  Topic<wire::Tick> topic_a(a);
  Topic<wire::Tick> topic_b(b);
  Writer<wire::Tick> writer(topic_a);
  Reader<wire::Tick> reader(topic_b);
  EXPECT_TRUE(writer.wait_for_readers(1, testing::kDeadline));
  EXPECT_TRUE(writer.write(wire::Tick()));
  EXPECT_EQ(testing::Collect(reader, [](const auto& g) { return !g.empty(); }).size(), 1u);
  return testing::MappedShmFiles();
}

bool AnyFastDdsFile(const std::set<std::string>& files) {
  return std::any_of(files.begin(), files.end(),
                     [](const std::string& f) { return f.rfind("/dev/shm/fastrtps_", 0) == 0; });
}

// The default profile carries user data over UDP: a process killed inside a
// shared-memory push would leave its peers' ports locked (loopback.xml).
TEST(LoopbackProfile, LocalUserDataGoesOverUdpNotSharedMemory) {
  EXPECT_FALSE(AnyFastDdsFile(ShmFilesOfAnExchange(ResolveProfile())));
}

TEST(LoopbackProfile, TheShmVariantCarriesLocalUserDataThroughSharedMemory) {
  const std::string shm_profile = LAMAS_SOURCE_DIR "/deploy/profiles/loopback-shm.xml";
  EXPECT_TRUE(AnyFastDdsFile(ShmFilesOfAnExchange(ProfileSelection{shm_profile}))) << "no Fast DDS segment mapped";
}

// Fast DDS's default maxInitialPeersRange of 4 means participants 4 and 5 of
// a domain on one host never contact each other; the profile raises it to 32.
TEST(LoopbackProfile, TheFifthAndSixthParticipantOnAHostFindEachOther) {
  std::vector<Participant> participants;
  for (int i = 0; i < 6; ++i) participants.emplace_back(testing::ProcessDomain());
  Topic<wire::Tick> topic_4(participants[4]);
  Topic<wire::Tick> topic_5(participants[5]);
  Writer<wire::Tick> writer(topic_4);
  Reader<wire::Tick> reader(topic_5);
  ASSERT_TRUE(writer.wait_for_readers(1, testing::kDeadline));
  ASSERT_TRUE(writer.write(wire::Tick()));
  EXPECT_EQ(testing::Collect(reader, [](const auto& g) { return !g.empty(); }).size(), 1u);
}

}  // namespace
}  // namespace lamas::dds
