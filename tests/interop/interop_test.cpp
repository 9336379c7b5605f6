// The IDL is the contract (issue 10, Build item 7): a participant of another
// vendor, Eclipse Cyclone DDS with types that idlc generated from
// idl/lamas_wire.idl (tests/interop/cyclone_peer.c), joins a `lamas launch`
// run on the loopback profile, decodes every topic, and is refused by the
// store when it writes reinforcement batches of another run.
#include <chrono>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tests/dds/support.hpp"
#include "tests/support/command_runner.hpp"

namespace lamas::testing {
namespace {

using std::chrono::seconds;

// The run's DDS partition is lamas.interop, the one cyclone_peer joins.
const std::string kRunFlags = "--game gg1 --algorithm proposed --mode lockstep --walkers 2 --run interop";

std::string Lamas(const std::string& command) { return std::string(LAMAS_BIN_DIR) + "/lamas " + command; }

// cyclone_peer on this process's domain, configured by the shipped
// deploy/interop/cyclonedds-loopback.xml; ready once its readers exist.
// ChildProcess ends it by pid (SIGTERM, then SIGKILL) if the test fails first.
class CyclonePeer {
 public:
  explicit CyclonePeer(std::vector<std::string> args)
      : child_(LAMAS_CYCLONE_PEER, WithDomain(std::move(args)),
               {"CYCLONEDDS_URI=file://" + std::string(LAMAS_CYCLONE_CONFIG)}) {}
  bool ready() { return child_.read_line(std::chrono::milliseconds(10000)) == "ready"; }
  // Its "result {...}" line without the prefix ("" if none within `timeout`),
  // and its exit code in `exit_code`.
  std::string result(std::chrono::milliseconds timeout, int& exit_code) {
    std::string line = child_.read_line(timeout);
    exit_code = line.empty() ? -1 : child_.wait();
    return line.rfind("result ", 0) == 0 ? line.substr(7) : std::string();
  }

 private:
  static std::vector<std::string> WithDomain(std::vector<std::string> args) {
    args.insert(args.begin() + 1, std::to_string(dds::testing::ProcessDomain()));
    return args;
  }
  dds::testing::ChildProcess child_;
};

CommandResult LaunchRun(const std::string& flags) {
  return RunCommand(Lamas("launch --json --quiet --domain " + std::to_string(dds::testing::ProcessDomain()) + " " +
                          kRunFlags + " " + flags));
}

std::string InProcessTable(const std::string& flags) {
  const CommandResult train = RunCommand(Lamas("train --runs 1 --json --game gg1 --algorithm proposed " + flags));
  EXPECT_EQ(train.exit_code, 0) << train.err;
  return JsonField(train.out, "table_sha256");
}

struct PeerRun {
  CommandResult launch;
  std::string seen;  // the peer's result object
  int peer_exit = -1;
};

// Starts cyclone_peer with `peer_args`, waits until its readers exist, then
// runs `lamas launch` with `flags` beside it.
PeerRun RunBeside(std::vector<std::string> peer_args, const std::string& flags) {
  PeerRun run;
  CyclonePeer peer(std::move(peer_args));
  if (!peer.ready()) {
    run.launch.err = "cyclone_peer never printed ready";
    return run;
  }
  run.launch = LaunchRun(flags);
  run.seen = peer.result(std::chrono::milliseconds(45000), run.peer_exit);
  return run;
}

TEST(CycloneInterop, ACycloneParticipantReceivesAndDecodesEveryTopicOfALockstepRun) {
  const std::string flags = "--episodes 20 --seed 31";
  const auto [launch, seen, peer_exit] = RunBeside({"watch", "40", "20"}, flags);
  ASSERT_EQ(launch.exit_code, 0) << launch.err;
  ASSERT_FALSE(seen.empty());
  EXPECT_EQ(peer_exit, 0) << seen;
  EXPECT_EQ(JsonField(seen, "errors"), "0") << JsonField(seen, "first_error");
  EXPECT_EQ(JsonField(seen, "run_id"), JsonField(launch.out, "run_id"));
  const long steps = std::stol(JsonField(launch.out, "steps"));
  ASSERT_GT(steps, 0);
  // Every step of the volatile streams from the moment their writers matched
  // the Cyclone reader (discovery races the referee's first steps: about ten
  // steps at most here) to the end; a stalled step's Tick and Transition are
  // announced again, so samples may exceed steps. The durable EpisodeReports
  // all arrive, and their steps add up to the run's.
  const long first_tick = std::stol(JsonField(seen, "first_tick"));
  EXPECT_LT(first_tick, steps / 2);  // it joined early in the run
  EXPECT_EQ(std::stol(JsonField(seen, "distinct_ticks")), steps - first_tick);
  EXPECT_EQ(std::stol(JsonField(seen, "distinct_transitions")),
            steps - std::stol(JsonField(seen, "first_transition")));
  EXPECT_EQ(JsonField(seen, "missed_actions"), "0");
  EXPECT_EQ(JsonField(seen, "episodes"), "20");
  EXPECT_EQ(std::stol(JsonField(seen, "report_steps")), steps);
  for (const char* topic : {"game_spec", "reinforcement", "automaton_shard", "store_stats", "walker_heartbeat",
                            "walker_assignment"}) {
    EXPECT_GT(std::stol(JsonField(seen, topic)), 0) << topic;
  }
  EXPECT_GT(std::stol(JsonField(seen, "shard_automata")), 0);
  EXPECT_EQ(JsonField(seen, "store_rejected"), "0");
  // A silent reader of another vendor changes nothing.
  EXPECT_EQ(JsonField(launch.out, "table_sha256"), InProcessTable(flags));
}

TEST(CycloneInterop, TheStoreRejectsAndCountsCycloneBatchesWithAWrongRunId) {
  constexpr int kBatches = 5;
  const std::string flags = "--episodes 150 --seed 32";
  const auto [launch, seen, peer_exit] = RunBeside({"inject", "40", std::to_string(kBatches)}, flags);
  ASSERT_EQ(launch.exit_code, 0) << launch.err;
  ASSERT_FALSE(seen.empty());
  EXPECT_EQ(peer_exit, 0) << seen;
  EXPECT_EQ(JsonField(seen, "store_wrong_run"), std::to_string(kBatches));
  // The referee's summary counts them too, and the table is untouched.
  EXPECT_EQ(JsonField(launch.out, "store_rejected"), std::to_string(kBatches));
  EXPECT_EQ(JsonField(launch.out, "table_sha256"), InProcessTable(flags));
}

}  // namespace
}  // namespace lamas::testing
