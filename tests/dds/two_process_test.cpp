// Two processes on the loopback profile: durable keyed shards cross the
// process boundary, a stalled walker's heartbeat writer is reported lost, and
// the peer leaves no /dev/shm files behind after a clean SIGTERM (on the SHM
// variant of the profile; the default uses none).
#include <gtest/gtest.h>

#include <signal.h>

#include <set>

#include "common/dds/reader.hpp"
#include "common/dds/writer.hpp"
#include "tests/dds/collect.hpp"
#include "tests/dds/support.hpp"
#include "tests/dds/wire_samples.hpp"

namespace lamas::dds {
namespace {

using namespace std::chrono_literals;
using testing::ChildProcess;

// The default profile has no shared memory; the cleanup check needs its SHM variant.
const std::string kShmProfile = LAMAS_SOURCE_DIR "/deploy/profiles/loopback-shm.xml";

ChildProcess StartPeer(const std::string& role, const std::string& arg, const std::vector<std::string>& env = {}) {
  return ChildProcess(LAMAS_DDS_TEST_PEER, {role, std::to_string(testing::ProcessDomain()), arg}, env);
}

// SIGTERMs the peer and returns the /dev/shm files it reported as mapped.
std::set<std::string> StopPeer(ChildProcess& peer, int* exit_code) {
  peer.signal(SIGTERM);
  std::set<std::string> files;
  for (std::string line = peer.read_line(testing::kDeadline); line != "done" && !line.empty();
       line = peer.read_line(testing::kDeadline)) {
    if (line.rfind("shm ", 0) == 0) files.insert(line.substr(4));
  }
  *exit_code = peer.wait();
  return files;
}

TEST(TwoProcesses, DurableShardsWrittenByAnotherProcessReachALateReaderAndItCleansUp) {
  constexpr std::uint32_t kShards = 40;
  auto peer = StartPeer("shard-writer", std::to_string(kShards), {"LAMAS_DDS_PROFILE=" + kShmProfile});
  ASSERT_EQ(peer.read_line(testing::kDeadline), "ready");

  std::set<std::uint32_t> ids;
  std::set<std::string> ours;
  {
    Participant participant(testing::ProcessDomain(), ProfileSelection{kShmProfile});
    Topic<wire::AutomatonShard> topic(participant);
    Reader<wire::AutomatonShard> reader(topic);
    const auto got = testing::Collect(reader, [](const auto& g) { return g.size() >= kShards; });
    for (const auto& shard : got) {
      ids.insert(shard.shard());
      EXPECT_EQ(protocol::ShardView(shard).probabilities(shard.first_automaton())[0],
                testing::ExpectedFirstProbability(shard.shard(), 1));
    }
    ours = testing::MappedShmFiles();
  }
  EXPECT_EQ(ids.size(), kShards);

  int exit_code = -1;
  const std::set<std::string> theirs = StopPeer(peer, &exit_code);
  EXPECT_EQ(exit_code, 0);
  EXPECT_FALSE(theirs.empty());
  for (const std::string& file : testing::ExistingFiles(testing::WithCompanionFiles(theirs))) {
    ADD_FAILURE() << file << " left behind by the peer";
  }
  for (const std::string& file : testing::ExistingFiles(testing::WithCompanionFiles(ours))) {
    ADD_FAILURE() << file << " left behind by this process";
  }
}

TEST(TwoProcesses, AStalledWalkersHeartbeatWriterIsReportedLost) {
  Participant participant(testing::ProcessDomain());
  Topic<wire::WalkerHeartbeat> topic(participant);
  Reader<wire::WalkerHeartbeat> reader(topic);
  auto peer = StartPeer("heartbeat", "walker-7");
  ASSERT_EQ(peer.read_line(testing::kDeadline), "ready");

  WaitSetLoop loop;
  loop.attach(reader);
  std::optional<eprosima::fastdds::dds::InstanceHandle_t> walker;  // its writer
  eprosima::fastdds::dds::InstanceHandle_t instance;                // its heartbeat instance
  bool lost = false;
  const auto deadline = std::chrono::steady_clock::now() + testing::kDeadline;
  while (!lost && std::chrono::steady_clock::now() < deadline) {
    // The participant's lease (also 1 s) may run out first: then Fast DDS drops
    // the writer without reporting lost liveliness, and the reader has no
    // writer left.
    eprosima::fastdds::dds::SubscriptionMatchedStatus matched;
    reader.native().get_subscription_matched_status(matched);
    if (walker && matched.current_count == 0) lost = true;
    if (lost || !loop.wait(50ms).contains(reader)) continue;
    for (const auto& sample : reader.take_samples()) {
      if (sample.valid && sample.data.walker().to_string() == "walker-7" && !walker) {
        walker = sample.publication;
        instance = sample.instance;
        peer.signal(SIGSTOP);  // alive but silent: its 1 s liveliness lease runs out
      }
      // Two ways to learn it, whichever 1 s lease runs out first: the writer's
      // liveliness (the writer is named) or the participant's (its instance
      // loses its last writer).
      const bool ours = walker && (sample.publication == *walker || sample.instance == instance);
      if (ours && !sample.valid && !sample.alive) lost = true;
    }
  }
  peer.signal(SIGCONT);
  EXPECT_TRUE(walker.has_value()) << "no heartbeat received";
  EXPECT_TRUE(lost) << "the stalled walker's writer was never reported lost";

  int exit_code = -1;
  StopPeer(peer, &exit_code);
  EXPECT_EQ(exit_code, 0);
}

}  // namespace
}  // namespace lamas::dds
