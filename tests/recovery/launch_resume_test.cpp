// Ctrl-C keeps the work of `lamas launch` (issue 11): SIGINT or SIGTERM of a
// launch stops every role, leaves the store's checkpoint and the outputs so
// far in OUT (summary.json marked interrupted) and prints the command that
// resumes; `lamas launch --resume OUT` continues from the checkpoint and a
// lockstep run ends with the uninterrupted in-process table, episodes.csv and
// Nash-path figures, with one store and with the table over two store
// partitions (issue 14: the referee resumes from partition 0's checkpoint).
// The signal is sent once the checkpoint on disk has passed a step (no sleeps).
#include <gtest/gtest.h>
#include <signal.h>

#include <filesystem>
#include <fstream>

#include "tests/recovery/recovery_support.hpp"

namespace lamas::testing {
namespace {

using std::chrono::seconds;

int CsvRows(const std::string& path) {
  std::ifstream csv(path);
  int rows = -1;  // the header
  for (std::string line; std::getline(csv, line);) rows += line.empty() ? 0 : 1;
  return rows;
}

std::string Logs(const RunUnderTest& run) {
  std::string text;
  for (const char* name : {"launch", "resume"}) text += std::string("--- ") + name + ": " + ReadText(run.log(name));
  for (const char* role : {"store", "store-0", "store-1", "referee", "agent-0", "agent-1", "walker-0", "walker-1"}) {
    text += std::string("\n--- ") + role + ": " + ReadText(run.out() + "/logs/" + role + ".log");
  }
  return text;
}

// Interrupts a lockstep launch over `stores` store processes with `signal`
// past step 300, checks what it kept, resumes it and checks the end.
void ExpectInterruptedLaunchResumesToTheUninterruptedTable(int signal, int stores = 1) {
  constexpr int kEpisodes = 300;
  RunUnderTest run;
  std::vector<std::string> args = {"launch", "--domain", run.domain(), "--out", run.out(), "--walkers", "2", "--quiet"};
  for (const std::string& flag : RunFlags(kEpisodes)) args.push_back(flag);
  if (stores > 1) args.insert(args.end(), {"--stores", std::to_string(stores)});
  const std::string checkpoint = stores == 1 ? run.checkpoint() : run.out() + "/store-0.ckpt";
  const pid_t launch = run.group.start("launch", kLamas, args, run.log("launch"));
  ASSERT_TRUE(WaitUntil([&] { return CheckpointVersion(checkpoint) >= 300; }, seconds(120))) << Logs(run);
  ASSERT_EQ(::kill(launch, signal), 0);
  ASSERT_TRUE(run.group.wait_for("launch", seconds(60))) << Logs(run);
  EXPECT_EQ(run.group.exits().at("launch").code, 128 + signal) << Logs(run);

  // What was kept: the checkpoint, the finished episodes, a summary marked
  // interrupted, and the exact command that resumes.
  const std::optional<proto::StoreCheckpoint> kept = ReadCheckpoint(checkpoint);
  ASSERT_TRUE(kept.has_value()) << Logs(run);
  const std::string launch_log = ReadText(run.log("launch"));
  const std::string resume = kLamas + " launch --resume " + run.out();
  EXPECT_NE(launch_log.find("lamas launch: to resume: " + resume + "\n"), std::string::npos) << launch_log;
  const std::string summary = ReadText(run.out() + "/summary.json");
  EXPECT_EQ(JsonField(summary, "interrupted"), "true") << summary;
  EXPECT_EQ(JsonField(summary, "resume_command"), resume) << summary;
  const int finished = CsvRows(run.out() + "/episodes.csv");
  EXPECT_EQ(std::to_string(finished), JsonField(summary, "episodes_finished")) << summary;
  EXPECT_EQ(finished, kept->episodes_size());
  EXPECT_GE(finished, 2);  // 300 steps hold at least two whole episodes of at most 100 steps
  EXPECT_LT(finished, kEpisodes);

  run.group.start("resume", kLamas, {"launch", "--resume", run.out(), "--quiet"}, run.log("resume"));
  ASSERT_TRUE(run.group.wait_for("resume", seconds(300))) << Logs(run);
  ASSERT_EQ(run.group.exits().at("resume").code, 0) << Logs(run);
  TempDir in_process;
  const std::string resumed = ReadText(run.out() + "/summary.json");
  EXPECT_EQ(JsonField(resumed, "table_sha256"), UninterruptedTableSha(kEpisodes, in_process.path())) << resumed;
  EXPECT_EQ(JsonField(resumed, "interrupted"), "");
  EXPECT_EQ(JsonField(resumed, "resumed_at_step"), std::to_string(kept->step())) << resumed;
  // Every episode as in process, the Nash-path verdicts of those before the
  // interruption included: the resumed referee replays them to judge them.
  EXPECT_EQ(ReadText(run.out() + "/episodes.csv"), ReadText(in_process.path() + "/episodes.csv"));
  EXPECT_EQ(JsonField(resumed, "resumed_episodes_replayed"), "true") << resumed;
  const std::string uninterrupted = ReadText(in_process.path() + "/summary.json");
  for (const char* key : {"runs_on_nash_path", "median_episodes_to_nash", "mean_nashconv"}) {
    EXPECT_EQ(JsonField(resumed, key), JsonField(uninterrupted, key)) << key;
  }
}

TEST(LaunchResume, SigintKeepsTheWorkAndResumeEndsWithTheUninterruptedTable) {
  ExpectInterruptedLaunchResumesToTheUninterruptedTable(SIGINT);
}

TEST(LaunchResume, SigtermKeepsTheWorkAndResumeEndsWithTheUninterruptedTable) {
  ExpectInterruptedLaunchResumesToTheUninterruptedTable(SIGTERM);
}

TEST(LaunchResume, SigintOfALaunchOverTwoStorePartitionsKeepsTheWorkAndResumeEndsWithTheUninterruptedTable) {
  ExpectInterruptedLaunchResumesToTheUninterruptedTable(SIGINT, /*stores=*/2);
}

}  // namespace
}  // namespace lamas::testing
