// Runs are isolated on a shared domain (issue 10, item 5; design section 2):
// every run is a DDS partition named by --run, so two launches on one domain
// never see each other's samples, and a launch whose name is in use is
// refused at once (exit 2, one line), never hanging and never touching the
// other run. The real executables, two whole topologies at a time.
#include <gtest/gtest.h>

#include "common/net/run_directory.hpp"
#include "tests/net/net_support.hpp"

namespace lamas::protocol {}
namespace lamas::net::testing {
using namespace lamas::protocol;  // NOLINT: the roles are built on the protocol core
namespace {

using lamas::testing::JsonField;
using lamas::testing::ReadText;
using lamas::testing::TempDir;

constexpr int kEpisodes = 150;

std::vector<std::string> LaunchArgs(const std::string& run, int seed, const std::string& out) {
  return {"launch", "--quiet", "--json", "--domain", std::to_string(Domain()), "--run", run,
          "--game", "gg1", "--algorithm", "proposed", "--episodes", std::to_string(kEpisodes),
          "--seed", std::to_string(seed), "--mode", "lockstep", "--walkers", "2", "--out", out};
}

std::string TrainHash(int seed) {
  return JsonField(TrainSummary(QuickRunFlags(kEpisodes, seed)), "table_sha256");
}

TEST(RunIsolation, TwoLockstepLaunchesOnOneDomainEachEndWithTheirOwnTableAClashingNameIsRefusedAndAWalkerWithoutRunAsks) {
  // 150 episodes: long enough (about 5 s each here) for the clash and the walker to meet both runs.
  TempDir dir;
  ProcessGroup group;
  group.start("run-a", Bin("lamas"), LaunchArgs("iso-a", 21, dir.path() + "/a"), dir.path() + "/a.log");
  group.start("run-b", Bin("lamas"), LaunchArgs("iso-b", 22, dir.path() + "/b"), dir.path() + "/b.log");
  // Both runs are on the domain (their participants announce them).
  RunDirectory directory(NodeOn(Domain()));
  StopSource never;
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (directory.runs() != std::vector<std::string>{"iso-a", "iso-b"} && std::chrono::steady_clock::now() < give_up) {
    directory.wait_change(std::chrono::seconds(1), never);
  }
  ASSERT_EQ(directory.runs(), (std::vector<std::string>{"iso-a", "iso-b"}));

  group.start("clash", Bin("lamas"), LaunchArgs("iso-a", 23, dir.path() + "/c"), dir.path() + "/c.log");
  // A walker without --run joins the only run on the domain; with two it
  // names them and stops (exit 2) rather than pick one.
  group.start("walker", Bin("lamas-walker"), {"--domain", std::to_string(Domain())}, dir.path() + "/walker.log");
  // The bound: refused within 5 s (the probe gives up after 1.5 s).
  ASSERT_TRUE(group.wait_for("clash", std::chrono::seconds(5))) << ReadText(dir.path() + "/c.log");
  EXPECT_EQ(group.exits().at("clash").code, 2);
  const std::string refusal = ReadText(dir.path() + "/c.log");
  EXPECT_NE(refusal.find("run 'iso-a' is already in use on DDS domain"), std::string::npos) << refusal;
  EXPECT_EQ(std::count(refusal.begin(), refusal.end(), '\n'), 1) << refusal;

  ASSERT_TRUE(group.wait_for("walker", std::chrono::seconds(30))) << ReadText(dir.path() + "/walker.log");
  EXPECT_EQ(group.exits().at("walker").code, 2);
  const std::string walker = ReadText(dir.path() + "/walker.log");
  EXPECT_NE(walker.find("2 runs on DDS domain"), std::string::npos) << walker;
  EXPECT_NE(walker.find("iso-a, iso-b"), std::string::npos) << walker;

  ASSERT_TRUE(group.wait_for("run-a", std::chrono::minutes(5))) << ReadText(dir.path() + "/a.log");
  ASSERT_TRUE(group.wait_for("run-b", std::chrono::minutes(5))) << ReadText(dir.path() + "/b.log");
  EXPECT_EQ(group.exits().at("run-a").code, 0) << ReadText(dir.path() + "/a.log");
  EXPECT_EQ(group.exits().at("run-b").code, 0) << ReadText(dir.path() + "/b.log");
  const std::string a = ReadText(dir.path() + "/a/summary.json");
  const std::string b = ReadText(dir.path() + "/b/summary.json");
  EXPECT_EQ(JsonField(a, "table_sha256"), TrainHash(21));
  EXPECT_EQ(JsonField(b, "table_sha256"), TrainHash(22));
  EXPECT_EQ(JsonField(a, "run"), "iso-a");
  EXPECT_EQ(JsonField(b, "run"), "iso-b");
  EXPECT_EQ(JsonField(a, "store_rejected"), "0");
  EXPECT_EQ(JsonField(b, "store_rejected"), "0");
}

}  // namespace
}  // namespace lamas::net::testing
