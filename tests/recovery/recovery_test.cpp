// Recovery of the networked system with the real executables (issue 5,
// "Recovery"): the supervisor restarts what dies, the store resumes from its
// checkpoint, the referee resumes at the store's position (partition 0's over
// several store partitions), a missing agent is
// reported and waited for, and nothing is lost or applied twice (the final
// table equals the uninterrupted in-process run's). Each test runs on its own
// DDS domain (its process's pid) and cleans up its processes on failure too.
#include <gtest/gtest.h>
#include <signal.h>

#include <fstream>
#include <functional>
#include <iostream>
#include <thread>

#include "common/automata/probability_table.hpp"
#include "common/games/grid_games.hpp"
#include "common/persistence/checkpoint.hpp"
#include "common/persistence/checkpoint_table.hpp"
#include "common/persistence/step_log.hpp"
#include "common/protocol/machines.hpp"
#include "common/protocol/store_core.hpp"
#include "tests/recovery/recovery_support.hpp"

namespace lamas::testing {
namespace {

using std::chrono::milliseconds;
using std::chrono::seconds;
using Clock = std::chrono::steady_clock;

std::vector<std::string> LaunchArgs(const RunUnderTest& run, int episodes, std::vector<std::string> extra = {}) {
  std::vector<std::string> args = {"launch", "--domain", run.domain(), "--out", run.out(), "--walkers", "2", "--quiet"};
  for (const std::string& flag : RunFlags(episodes)) args.push_back(flag);
  args.insert(args.end(), extra.begin(), extra.end());
  return args;
}

// Starts `lamas launch`; returns its pid.
pid_t Launch(RunUnderTest& run, int episodes, std::vector<std::string> extra = {}) {
  return run.group.start("launch", kLamas, LaunchArgs(run, episodes, std::move(extra)), run.log("launch"));
}

// Waits for the launch to end; its exit code, or -1 when it did not end.
int LaunchExit(RunUnderTest& run) {
  // Generous: on a loaded 2-core machine an async run slows down a lot, and
  // one that never finds the Nash path plays every episode to max_steps
  // (600 episodes: 217 s beside the reproduction test, 11 s when it learns).
  if (!run.group.wait_for("launch", seconds(480))) return -1;
  return run.group.exits().at("launch").code;
}

std::string Summary(const RunUnderTest& run) { return ReadText(run.out() + "/summary.json"); }

int EpisodeRows(const RunUnderTest& run) {
  std::ifstream csv(run.out() + "/episodes.csv");
  std::string line;
  int rows = -1;  // the header
  while (std::getline(csv, line)) rows += line.empty() ? 0 : 1;
  return rows;
}

std::string Diagnostics(const RunUnderTest& run) {
  std::string text = "launch: " + ReadText(run.log("launch"));
  for (const char* role : {"store", "store-0", "store-1", "referee", "agent-0", "agent-1", "walker-0", "walker-1"}) {
    text += std::string("\n--- ") + role + ": " + ReadText(run.out() + "/logs/" + role + ".log");
  }
  return text + ChildStacks(run.group.pid_of("launch"));
}

TEST(Recovery, LockstepRunWithKilledStoreAndWalkerEndsWithTheUninterruptedTable) {
  // Long enough that the walker dies mid-run after the store's restart (about 2,000 steps).
  constexpr int kEpisodes = 400;
  RunUnderTest run;
  const pid_t launch = Launch(run, kEpisodes);
  ASSERT_TRUE(WaitUntil([&] { return CheckpointVersion(run.checkpoint()) >= 80; }, seconds(60))) << Diagnostics(run);

  const pid_t store = ChildOf(launch, "lamas-store");
  ASSERT_GT(store, 0);
  ASSERT_EQ(::kill(store, SIGKILL), 0);
  const Clock::time_point killed = Clock::now();
  const std::int64_t at_kill = CheckpointVersion(run.checkpoint());
  ASSERT_TRUE(WaitUntil([&] { return CheckpointVersion(run.checkpoint()) > at_kill; }, seconds(30)))
      << Diagnostics(run);
  std::cout << "figure: store SIGKILL -> first step applied by the restarted store: "
            << std::chrono::duration<double>(Clock::now() - killed).count() << " s (at version " << at_kill
            << ")" << std::endl;

  const pid_t walker = ChildOf(launch, "lamas-walker");
  ASSERT_GT(walker, 0);
  ASSERT_EQ(::kill(walker, SIGKILL), 0);

  ASSERT_EQ(LaunchExit(run), 0) << Diagnostics(run);
  const std::string log = ReadText(run.log("launch"));
  EXPECT_NE(log.find("store (pid " + std::to_string(store) + ") killed by signal 9; restarted as pid"),
            std::string::npos) << log;
  EXPECT_NE(log.find("(pid " + std::to_string(walker) + ") killed by signal 9; restarted as pid"),
            std::string::npos) << log;
  EXPECT_NE(ReadText(run.out() + "/logs/store.log").find("lamas-store: resumed run"), std::string::npos);
  // Killed between full checkpoints (every 256 steps by default): the steps
  // after the last one came back from the step log.
  if (at_kill % protocol::kFullCheckpointEverySteps != 0) {
    EXPECT_NE(
        ReadText(run.out() + "/logs/store.log").find("logged after the full checkpoint replayed"),
        std::string::npos)
        << Diagnostics(run);
  }
  EXPECT_EQ(EpisodeRows(run), kEpisodes);
  EXPECT_EQ(JsonField(Summary(run), "table_sha256"), UninterruptedTableSha(kEpisodes)) << Diagnostics(run);
}

// Starts a lockstep launch of `episodes` over two store partitions and, once
// the checkpoint `checkpoint` has passed version 80, SIGKILLs the child that
// `victim(launch pid)` finds; returns its pid (-1, the test failed, when not).
pid_t KillMidPartitionedRun(RunUnderTest& run, int episodes, const std::string& checkpoint,
                            const std::function<pid_t(pid_t)>& victim) {
  const pid_t launch = Launch(run, episodes, {"--stores", "2"});
  if (!WaitUntil([&] { return CheckpointVersion(checkpoint) >= 80; }, seconds(60))) {
    ADD_FAILURE() << checkpoint << " never passed version 80: " << Diagnostics(run);
    return -1;
  }
  const pid_t pid = victim(launch);
  if (pid <= 0 || ::kill(pid, SIGKILL) != 0) {
    ADD_FAILURE() << "no child to kill: " << Diagnostics(run);
    return -1;
  }
  return pid;
}

// Issue 14: one store partition of two SIGKILLed mid-run comes back from its
// own checkpoint (the table at its version and the step it had announced)
// while the other goes on, and the run ends with the uninterrupted table.
TEST(Recovery, LockstepRunWithAKilledStorePartitionEndsWithTheUninterruptedTable) {
  constexpr int kEpisodes = 200;
  RunUnderTest run;
  const std::string checkpoint = run.out() + "/store-1.ckpt";
  const pid_t store = KillMidPartitionedRun(run, kEpisodes, checkpoint,
                                            [](pid_t launch) { return ChildOfWithArg(launch, "lamas-store", "1/2"); });
  ASSERT_GT(store, 0);
  const std::int64_t at_kill = CheckpointVersion(checkpoint);
  ASSERT_TRUE(WaitUntil([&] { return CheckpointVersion(checkpoint) > at_kill; }, seconds(30))) << Diagnostics(run);

  ASSERT_EQ(LaunchExit(run), 0) << Diagnostics(run);
  const std::string log = ReadText(run.log("launch"));
  EXPECT_NE(log.find("store-1 (pid " + std::to_string(store) + ") killed by signal 9; restarted as pid"),
            std::string::npos) << log;
  EXPECT_NE(ReadText(run.out() + "/logs/store-1.log").find("resumed run"), std::string::npos);
  EXPECT_EQ(EpisodeRows(run), kEpisodes);
  EXPECT_EQ(JsonField(Summary(run), "table_sha256"), UninterruptedTableSha(kEpisodes)) << Diagnostics(run);
}

// Issue 14: the referee of a lockstep run over two store partitions,
// SIGKILLed mid-run, is restarted by the launcher as the single store's is
// and continues from partition 0's checkpoint (the run position, the step it
// holds with its Transition, the episode log); the run ends with the
// uninterrupted in-process table and episodes.csv.
TEST(Recovery, LockstepRunOverTwoStorePartitionsWithAKilledRefereeEndsWithTheUninterruptedTable) {
  constexpr int kEpisodes = 200;
  RunUnderTest run;
  const std::string checkpoint = run.out() + "/store-0.ckpt";
  const pid_t referee = KillMidPartitionedRun(run, kEpisodes, checkpoint,
                                              [](pid_t launch) { return ChildOf(launch, "lamas-referee"); });
  ASSERT_GT(referee, 0);
  const Clock::time_point killed = Clock::now();
  const std::int64_t at_kill = CheckpointVersion(checkpoint);
  ASSERT_TRUE(WaitUntil([&] { return CheckpointVersion(checkpoint) > at_kill + 1; }, seconds(60))) << Diagnostics(run);
  std::cout << "figure: referee SIGKILL (2 store partitions) -> the restarted referee's run past step " << at_kill + 1
            << ": " << std::chrono::duration<double>(Clock::now() - killed).count() << " s" << std::endl;

  ASSERT_EQ(LaunchExit(run), 0) << Diagnostics(run);
  const std::string log = ReadText(run.log("launch"));
  EXPECT_NE(log.find("referee (pid " + std::to_string(referee) + ") killed by signal 9; restarted as pid"),
            std::string::npos) << log;
  EXPECT_NE(ReadText(run.out() + "/logs/referee.log").find("resuming run"), std::string::npos) << Diagnostics(run);
  EXPECT_EQ(EpisodeRows(run), kEpisodes);
  TempDir in_process;
  EXPECT_EQ(JsonField(Summary(run), "table_sha256"), UninterruptedTableSha(kEpisodes, in_process.path()))
      << Diagnostics(run);
  EXPECT_EQ(ReadText(run.out() + "/episodes.csv"), ReadText(in_process.path() + "/episodes.csv"));
}

// A checkpoint of GG1's uniform table for run 77, seed 3, with `game_hash`.
void WriteGG1Checkpoint(const std::string& path, const std::string& game_hash) {
  const ProbabilityTable table(*MakeGG1());
  proto::StoreCheckpoint c = CheckpointFromTable(table, game_hash);
  c.set_run_id(77);
  c.set_seed(3);
  c.set_algorithm("proposed");
  c.set_old_state(MakeGG1()->start_state());
  WriteCheckpointAtomically(path, c);
}

TEST(Recovery, RefereeThatCannotResumeStopsWithOneLineAndLeavesTheCheckpoint) {
  RunUnderTest run;
  WriteGG1Checkpoint(run.checkpoint(), std::string(64, 'a'));
  const std::string before = ReadText(run.checkpoint());
  for (const char* mode : {"lockstep", "async"}) {
    std::string command = kBinDir + "/lamas-referee --quiet --domain " + run.domain() + " --mode " + mode +
                          " --resume-from " + run.checkpoint();
    for (const std::string& flag : RunFlags(10)) command += " " + flag;
    const CommandResult result = RunCommand(command);
    EXPECT_EQ(result.exit_code, 2) << result.err;
    EXPECT_EQ(Occurrences(result.err, "\n"), 1) << result.err;
    EXPECT_NE(result.err.find("lamas-referee: cannot resume"), std::string::npos) << result.err;
    EXPECT_NE(result.err.find("the checkpoint is left as it is"), std::string::npos) << result.err;
    EXPECT_EQ(ReadText(run.checkpoint()), before);
  }
}

TEST(Recovery, StoreRefusesACorruptedOrTruncatedCheckpointWithOneLineAndExitCode2) {
  RunUnderTest run;
  WriteGG1Checkpoint(run.checkpoint(), std::string(64, 'a'));
  const std::string good = ReadText(run.checkpoint());
  const std::string command =
      kBinDir + "/lamas-store --domain " + run.domain() + " --checkpoint " + run.checkpoint();
  std::string corrupted = good;
  corrupted[corrupted.size() / 2] ^= 0x5a;
  for (const auto& [bad, what] : {std::pair{corrupted, "checksum mismatch"},
                                  std::pair{good.substr(0, good.size() - 9), "file truncated or corrupted"}}) {
    WriteText(run.checkpoint(), bad);
    const CommandResult result = RunCommand(command);
    EXPECT_EQ(result.exit_code, 2) << result.err;
    EXPECT_EQ(Occurrences(result.err, "\n"), 1) << result.err;
    EXPECT_NE(result.err.find(what), std::string::npos) << result.err;
    EXPECT_EQ(ReadText(run.checkpoint()), bad);  // nothing overwritten
  }
}

// A crash tears only a step log's last record; one damaged with more of the
// log after it is refused (step_log.hpp), and nothing is cut off or rewritten.
TEST(Recovery, StoreRefusesAStepLogDamagedBeforeItsEndWithOneLineAndExitCode2) {
  RunUnderTest run;
  WriteGG1Checkpoint(run.checkpoint(), std::string(64, 'a'));
  const std::string steps = StepLogPathFor(run.checkpoint());
  {
    StepLogWriter log(steps);
    for (std::uint64_t version : {1, 2}) {
      proto::StepRecord record;
      record.mutable_header()->set_run_id(77);
      record.mutable_header()->set_version(version);
      log.append(record);
    }
  }
  std::string damaged = ReadText(steps);
  damaged[40] ^= 0x5a;  // inside the first record's payload (after its 36-byte frame header)
  WriteText(steps, damaged);
  const std::string checkpoint = ReadText(run.checkpoint());

  const CommandResult result = RunCommand(kBinDir + "/lamas-store --domain " + run.domain() +
                                          " --checkpoint " + run.checkpoint());
  EXPECT_EQ(result.exit_code, 2) << result.err;
  EXPECT_EQ(Occurrences(result.err, "\n"), 1) << result.err;
  EXPECT_NE(result.err.find("step record 1 is corrupted (its checksum does not match)"),
            std::string::npos)
      << result.err;
  EXPECT_NE(result.err.find("truncate -s 0 " + steps), std::string::npos) << result.err;
  EXPECT_EQ(ReadText(steps), damaged);  // nothing cut off
  EXPECT_EQ(ReadText(run.checkpoint()), checkpoint);
}

TEST(Recovery, StoreKeepsAndUsesThePreviousGoodCheckpointWhenTheLatestIsCorrupted) {
  RunUnderTest run;
  WriteGG1Checkpoint(run.checkpoint(), std::string(64, 'a'));
  WriteGG1Checkpoint(run.checkpoint(), std::string(64, 'a'));  // the first becomes .prev
  const std::string prev = ReadText(BackupPathFor(run.checkpoint()));
  ASSERT_FALSE(prev.empty());
  const std::string truncated = ReadText(run.checkpoint()).substr(0, 100);
  WriteText(run.checkpoint(), truncated);

  run.group.start("store", kBinDir + "/lamas-store", {"--domain", run.domain(), "--checkpoint", run.checkpoint()},
                  run.log("store"));
  ASSERT_TRUE(WaitUntil([&] { return ReadText(run.log("store")).find("; using " + BackupPathFor(run.checkpoint())) !=
                                     std::string::npos; }, seconds(20))) << ReadText(run.log("store"));
  run.group.signal("store", SIGTERM);
  ASSERT_TRUE(run.group.wait_for("store", seconds(10)));
  EXPECT_EQ(ReadText(BackupPathFor(run.checkpoint())), prev);
  EXPECT_EQ(ReadText(run.checkpoint()), truncated);
}

}  // namespace
}  // namespace lamas::testing
