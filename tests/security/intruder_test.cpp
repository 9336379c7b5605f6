// Who does not belong cannot touch the store (issue 5, design section 4).
// A secure store and referee hold an async run (the referee waits for agents
// that never come, so the table stays uniform unless someone's batches are
// applied; async applies any well-formed batch at once). lamas-hostile then
// sends well-formed batches for this very run and tries to read the shards:
// without a certificate, with one of another CA, or with a valid certificate
// whose permissions do not allow writing reinforcements. The store must
// apply nothing (StoreStats and the table unchanged), and the intruder must
// read no shard. The last test is the control: an agent's certificate may
// write, and the same checks see its batches applied.
#include <gtest/gtest.h>

#include <thread>

#include "tests/dds/support.hpp"
#include "tests/net/net_support.hpp"
#include "tests/security/security_support.hpp"

namespace lamas::protocol {}
namespace lamas::net::testing {
using namespace lamas::protocol;  // NOLINT: the roles are built on the protocol core
namespace {

using lamas::testing::JsonField;
using std::chrono::milliseconds;
using std::chrono::seconds;

constexpr const char* kRunId = "4242";

class Intruder : public ::testing::Test {
 protected:
  void SetUp() override {
    const Keys& keys = TestKeys();
    topology_.start_store(SecurityArgs(keys.lamas));
    std::vector<std::string> referee = SecurityArgs(keys.lamas);
    referee.insert(referee.end(), {"--mode", "async", "--game", "gg1", "--episodes", "1", "--run-id", kRunId,
                                   "--startup-timeout", "600"});
    topology_.start_referee(referee);
    observer_.emplace(topology_.domain(), keys.lamas);
    spec_ = observer_->await_spec(seconds(30));
    const auto deadline = std::chrono::steady_clock::now() + seconds(30);
    while (!observer_->poll_table() && std::chrono::steady_clock::now() < deadline) {
      std::this_thread::sleep_for(milliseconds(20));
    }
    ASSERT_TRUE(observer_->poll_table());
    before_ = observer_->table();
  }

  // Runs lamas-hostile --attack valid for 4 s with `security` flags; its report.
  std::string attack(const std::vector<std::string>& security) {
    std::vector<std::string> args = {"--domain", std::to_string(topology_.domain()), "--attack", "valid",
                                     "--run-id", kRunId, "--game-hash", spec_->game_hash, "--automata",
                                     std::to_string(spec_->total_automata), "--seconds", "4", "--rate", "50"};
    args.insert(args.end(), security.begin(), security.end());
    lamas::dds::testing::ChildProcess hostile(Bin("lamas-hostile"), args);
    std::string report = hostile.read_line(seconds(40));
    while (!report.empty() && report.front() != '{') report = hostile.read_line(seconds(40));  // Fast DDS logs to stdout
    EXPECT_EQ(hostile.wait(), 0);
    return report;
  }

  // The store's StoreStats after the 500 ms stats period has passed twice.
  wire::StoreStats settled_stats() {
    std::this_thread::sleep_for(milliseconds(1200));
    observer_->poll_table();
    const auto stats = observer_->stats(seconds(10));
    EXPECT_TRUE(stats.has_value());
    return stats.value_or(wire::StoreStats{});
  }

  void expect_untouched(const std::string& report) {
    SCOPED_TRACE(report);
    ASSERT_FALSE(report.empty());
    EXPECT_EQ(JsonField(report, "shards_received"), "0");
    const wire::StoreStats stats = settled_stats();
    EXPECT_EQ(stats.batches(), 0u);
    EXPECT_EQ(stats.applied(), 0u);
    EXPECT_EQ(observer_->table(), before_);
  }

  Topology topology_;
  std::optional<SecureObserver> observer_;
  std::optional<RunSpec> spec_;
  std::vector<double> before_;
};

TEST_F(Intruder, WithoutCertificateCannotWriteOrReadTheStore) {
  const std::string report = attack({});
  EXPECT_NE(JsonField(report, "batches_sent"), "0");  // it did try: its writer just matched nobody
  expect_untouched(report);
}

TEST_F(Intruder, WithCertificateOfAnotherCaCannotWriteOrReadTheStore) {
  const std::string report = attack(SecurityArgs(TestKeys().other, "agent"));
  EXPECT_NE(JsonField(report, "batches_sent"), "0");
  expect_untouched(report);
}

TEST_F(Intruder, WithoutPermissionToWriteReinforcementsCannotWriteOrReadTheStore) {
  const std::string report = attack(SecurityArgs(TestKeys().lamas, "monitor"));
  EXPECT_EQ(JsonField(report, "writer_created"), "false");        // check_create_datawriter refused it
  EXPECT_EQ(JsonField(report, "shard_reader_created"), "false");  // and the shard reader
  expect_untouched(report);
}

TEST_F(Intruder, ControlAnAgentCertificateMayWriteAndItsBatchesAreApplied) {
  const std::string report = attack(SecurityArgs(TestKeys().lamas, "agent"));
  SCOPED_TRACE(report);
  EXPECT_NE(JsonField(report, "shards_received"), "0");
  const wire::StoreStats stats = settled_stats();
  EXPECT_GT(stats.applied(), 0u);
  EXPECT_NE(observer_->table(), before_);
}

}  // namespace
}  // namespace lamas::net::testing
