// The shipped profiles in deploy/profiles/: each parses and defines its
// participant profile, the Discovery Server profile refuses to start without
// ROS_DISCOVERY_SERVER, and two clients of a local `fast-discovery-server`
// (address from ROS_DISCOVERY_SERVER) exchange durable shards. Every profile
// is loaded in a peer process: Fast DDS's profile registry is process-wide.
#include <gtest/gtest.h>

#include <filesystem>

#include <signal.h>

#include "tests/dds/support.hpp"

namespace lamas::dds {
namespace {

using testing::ChildProcess;

const std::string kProfiles = LAMAS_SOURCE_DIR "/deploy/profiles/";
const std::string kDiscoveryServerProfile = kProfiles + "discovery-server.xml";
constexpr auto kWait = std::chrono::seconds(20);

std::string CheckProfile(const std::string& spec, const std::vector<std::string>& env = {}) {
  ChildProcess peer(LAMAS_DDS_TEST_PEER, {"check-profile", "-", spec}, env);
  const std::string line = peer.read_line(kWait);
  peer.wait();
  return line;
}

// Every .xml in deploy/profiles, so a new profile cannot be shipped untested.
TEST(ShippedProfiles, EachFileParsesAndDefinesItsParticipantProfile) {
  int checked = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kProfiles)) {
    if (entry.path().extension() != ".xml") continue;
    const std::string path = entry.path().string();
    const std::vector<std::string> env =
        path == kDiscoveryServerProfile ? std::vector<std::string>{"ROS_DISCOVERY_SERVER=127.0.0.1:11811"}
                                        : std::vector<std::string>{};
    EXPECT_EQ(CheckProfile(path, env), "ok") << path;
    ++checked;
  }
  EXPECT_GE(checked, 5);  // loopback, loopback-shm, cross-host, discovery-server, lossy-10
  EXPECT_EQ(CheckProfile("lamas_participant_static_server@" + kDiscoveryServerProfile,
                         {"ROS_DISCOVERY_SERVER"}),
            "ok");
}

TEST(ShippedProfiles, TheDiscoveryServerProfileNamesTheMissingVariable) {
  const std::string line = CheckProfile(kDiscoveryServerProfile, {"ROS_DISCOVERY_SERVER"});
  EXPECT_EQ(line.rfind("error: ", 0), 0u) << line;
  EXPECT_NE(line.find("ROS_DISCOVERY_SERVER"), std::string::npos) << line;
}

TEST(ShippedProfiles, TwoClientsOfADiscoveryServerExchangeShards) {
  const std::string port = std::to_string(testing::FreeUdpPort());
  ChildProcess server("/usr/bin/fast-discovery-server", {"-i", "0", "-l", "127.0.0.1", "-p", port});
  const std::vector<std::string> env = {"ROS_DISCOVERY_SERVER=127.0.0.1:" + port,
                                        "LAMAS_DDS_PROFILE=" + kDiscoveryServerProfile};
  const std::string domain = std::to_string(testing::ProcessDomain());
  ChildProcess writer(LAMAS_DDS_TEST_PEER, {"shard-writer", domain, "12"}, env);
  ASSERT_EQ(writer.read_line(kWait), "ready");
  ChildProcess reader(LAMAS_DDS_TEST_PEER, {"shard-reader", domain, "12"}, env);

  EXPECT_EQ(reader.read_line(kWait), "got 12");

  for (ChildProcess* peer : {&reader, &writer}) {
    peer->signal(SIGTERM);
    EXPECT_EQ(peer->wait(), 0);
  }
  server.signal(SIGINT);
  server.wait();
}

}  // namespace
}  // namespace lamas::dds
