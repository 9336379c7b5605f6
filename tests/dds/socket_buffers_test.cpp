// What the kernel grants a UDP socket, the warning for a publication that
// will not fit (common/dds/socket_buffers.hpp), and that every shipped UDP
// profile asks for buffers that hold a publication of the largest shipped grid.
#include "common/dds/socket_buffers.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "common/automata/probability_table.hpp"
#include "common/games/registry.hpp"
#include "common/protocol/shard_view.hpp"
#include "tests/dds/support.hpp"

namespace lamas::dds {
namespace {

constexpr std::uint64_t kDebianDefault =
    212992;  // rmem_default = rmem_max on a stock Debian 12 kernel
constexpr std::uint64_t kSixteenMiB = std::uint64_t{16} << 20;
const KernelSocketLimits kStock{kDebianDefault, kDebianDefault};

TEST(SocketBuffers, TheKernelCapsARequestAtRmemMaxAndDoublesIt) {
  EXPECT_EQ(GrantedReceiveBuffer(kSixteenMiB, kStock), 2 * kDebianDefault);
  EXPECT_EQ(GrantedReceiveBuffer(100000, kStock), 200000u);
  EXPECT_EQ(GrantedReceiveBuffer(kSixteenMiB, {kDebianDefault, 4194304}), 8388608u);
  EXPECT_EQ(GrantedReceiveBuffer(0, {kDebianDefault, 4194304}),
            kDebianDefault);  // asked for nothing: the default
}

TEST(SocketBuffers, APublicationThatFitsTheGrantedBufferGivesNoWarning) {
  EXPECT_FALSE(BurstWarning(2 * kDebianDefault, kSixteenMiB, kStock));
  EXPECT_FALSE(BurstWarning(8388608, kSixteenMiB, {kDebianDefault, 4194304}));
}

TEST(SocketBuffers, APublicationTooLargeForTheKernelsCapNamesTheSysctlToRaise) {
  const auto warning = BurstWarning(4'300'000, kSixteenMiB, kStock);
  ASSERT_TRUE(warning);
  EXPECT_NE(warning->find("4.3 MB"), std::string::npos) << *warning;
  EXPECT_NE(warning->find("0.426 MB"), std::string::npos) << *warning;
  EXPECT_NE(warning->find("net.core.rmem_max is 212992"), std::string::npos) << *warning;
  EXPECT_NE(warning->find("sysctl -w net.core.rmem_max=16777216 net.core.wmem_max=16777216"),
            std::string::npos)
      << *warning;
  EXPECT_EQ(warning->find("receiveBufferSize"), std::string::npos)
      << *warning;  // the profile is not the problem
  // A table larger than 32 MB needs a cap above 16 MiB: the advice says how much.
  const auto larger = BurstWarning(40'000'000, kSixteenMiB, kStock);
  ASSERT_TRUE(larger);
  EXPECT_NE(larger->find("net.core.rmem_max=20000000"), std::string::npos) << *larger;
}

TEST(SocketBuffers, APublicationTooLargeForTheProfilesRequestNamesTheProfile) {
  const KernelSocketLimits roomy{kDebianDefault, 4194304};
  const auto unset = BurstWarning(4'300'000, 0, roomy);
  ASSERT_TRUE(unset);
  EXPECT_NE(unset->find("sets no receiveBufferSize"), std::string::npos) << *unset;
  EXPECT_NE(unset->find("set receiveBufferSize to at least 2150000"), std::string::npos) << *unset;
  EXPECT_EQ(unset->find("sysctl"), std::string::npos) << *unset;  // the kernel allows enough
  const auto both = BurstWarning(4'300'000, 1'000'000, kStock);
  ASSERT_TRUE(both);
  EXPECT_NE(both->find("receiveBufferSize is 1000000"), std::string::npos) << *both;
  EXPECT_NE(both->find("sysctl -w"), std::string::npos) << *both;
}

TEST(SocketBuffers, KernelLimitsAreReadFromTheirFilesOrReportedAbsent) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("lamas_socket_buffers_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "rmem_default") << "212992\n";
  EXPECT_FALSE(ReadKernelSocketLimits(dir.string()));  // rmem_max missing
  std::ofstream(dir / "rmem_max") << "4194304\n";
  const auto limits = ReadKernelSocketLimits(dir.string());
  std::filesystem::remove_all(dir);
  ASSERT_TRUE(limits);
  EXPECT_EQ(limits->rmem_default, 212992u);
  EXPECT_EQ(limits->rmem_max, 4194304u);
  EXPECT_TRUE(ReadKernelSocketLimits());  // this host's /proc/sys/net/core
}

// A publication of the whole table is what a store sends each reader at once
// (a lockstep step with every dummy acting); the shipped profiles must ask for
// enough to hold the largest shipped grid's, so that only the kernel's cap can
// stand in the way (and lamas launch says so).
TEST(SocketBuffers, EveryShippedUdpProfileAsksForEnoughToHoldTheLargestShippedGridsTable) {
  std::uint64_t largest = 0;
  std::string largest_grid;
  for (const auto& entry : std::filesystem::directory_iterator(LAMAS_SOURCE_DIR "/deploy")) {
    if (entry.path().extension() != ".grid") continue;
    const ProbabilityTable table(*LoadGame(entry.path().string()));
    const std::uint64_t bytes =
        protocol::ShardPayloadBytes(table.num_automata(), table.num_probabilities());
    if (bytes > largest) {
      largest = bytes;
      largest_grid = entry.path().filename().string();
    }
  }
  ASSERT_GT(largest, 10'000'000u) << "deploy/open24x24.grid expected";
  int checked = 0;
  for (const auto& entry :
       std::filesystem::directory_iterator(LAMAS_SOURCE_DIR "/deploy/profiles")) {
    if (entry.path().extension() != ".xml") continue;
    const std::string path = entry.path().string();
    std::vector<std::string> env;
    if (path.ends_with("discovery-server.xml"))
      env.push_back("ROS_DISCOVERY_SERVER=127.0.0.1:11811");
    testing::ChildProcess peer(LAMAS_DDS_TEST_PEER, {"udp-buffer", "-", path}, env);
    const std::string line = peer.read_line(std::chrono::seconds(20));
    EXPECT_EQ(peer.wait(), 0) << path;
    if (line == "shm") continue;  // local user data over shared memory
    ASSERT_TRUE(!line.empty() && line.find_first_not_of("0123456789") == std::string::npos)
        << path << ": " << line;
    EXPECT_GE(2 * std::stoull(line), largest)
        << path << " asks for " << line << "; " << largest_grid << " needs " << largest;
    ++checked;
  }
  EXPECT_GE(checked, 4);  // loopback, lossy-10, discovery-server, cross-host
}

}  // namespace
}  // namespace lamas::dds
