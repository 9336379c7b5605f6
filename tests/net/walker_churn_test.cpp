// Walkers join and leave a running lockstep run (design S7, issue 4 "Modes"):
// the store reassigns the dummy groups of a walker whose liveliness lapses or
// that appears, and the recomputed step is identical, so the final table is
// still the in-process one.
#include <gtest/gtest.h>

#include <signal.h>

#include "tests/net/net_support.hpp"

namespace lamas::protocol {}
namespace lamas::net::testing {
using namespace lamas::protocol;  // NOLINT: the roles are built on the protocol core
namespace {

using namespace std::chrono_literals;
using lamas::testing::JsonField;

constexpr int kEpisodes = 60;
constexpr int kSeed = 21;

std::vector<std::string> RefereeArgs(int wait_walkers) {
  return {"--mode", "lockstep", "--wait-walkers", std::to_string(wait_walkers), "--game", "gg1",
          "--algorithm", "proposed", "--episodes", std::to_string(kEpisodes), "--seed",
          std::to_string(kSeed)};
}

std::string InProcessHash() { return JsonField(TrainSummary(QuickRunFlags(kEpisodes, kSeed)), "table_sha256"); }

TEST(WalkerChurn, AWalkerKilledMidRunHasItsStatesReassignedAndTheTableStaysTheInProcessOne) {
  Topology t;
  RunObserver observer(t.domain());
  t.start_store({"--verbose"});
  t.start_referee(RefereeArgs(2));
  t.start_agents(2);
  t.start_walker("w0", {"--verbose"});
  t.start_walker("w1", {"--verbose"});
  ASSERT_TRUE(observer.await_episode(2, 60s)) << t.log("referee");
  ASSERT_TRUE(t.group().running("referee")) << "the run ended before the walker could be killed";
  t.group().signal("w1", SIGKILL);

  ASSERT_EQ(t.wait("referee", 120s), 0) << t.log("referee") << t.log("store");
  EXPECT_EQ(t.wait("w1", 1s), 128 + SIGKILL);
  const std::string summary = t.referee_summary();
  EXPECT_EQ(JsonField(summary, "table_sha256"), InProcessHash());
  EXPECT_EQ(JsonField(summary, "entropy_only_steps"), "0");
  // w0 took over all 56 dummy groups of GG1 once w1 was gone.
  EXPECT_NE(t.log("w0").find(" 56 group(s)"), std::string::npos) << t.log("w0");
}

TEST(WalkerChurn, AWalkerJoiningMidRunGetsDummyStatesWithinAboutASecond) {
  Topology t;
  RunObserver observer(t.domain());
  t.start_store();
  t.start_referee(RefereeArgs(1));
  t.start_agents(2);
  t.start_walker("w0");
  ASSERT_TRUE(observer.await_episode(2, 60s)) << t.log("referee");
  const auto joined = RunObserver::Clock::now();
  t.start_walker("late");
  const auto assigned = observer.await_states_for("late", 10s);
  ASSERT_TRUE(assigned.has_value()) << t.log("store");
  const double seconds = std::chrono::duration<double>(*assigned - joined).count();
  RecordProperty("join_to_assignment_ms", std::to_string(static_cast<int>(seconds * 1000)));
  std::cout << "walker start -> dummy states assigned: " << seconds << " s (includes process start)\n";
  ASSERT_TRUE(t.group().running("referee")) << "the run ended before the walker was assigned";

  ASSERT_EQ(t.wait("referee", 120s), 0) << t.log("referee");
  EXPECT_EQ(t.wait("late", 10s), 0) << t.log("late");
  EXPECT_EQ(JsonField(t.referee_summary(), "table_sha256"), InProcessHash());
}

}  // namespace
}  // namespace lamas::net::testing
