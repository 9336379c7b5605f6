// Tests of the real `lamas launch` as a user meets it (issue 11): what it
// checks before any process starts (one line naming its own flag, exit 2, no
// colour codes), --resume of a directory that holds no launch, and the human
// summary at the end of a run.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <sstream>
#include <utility>
#include <vector>

#include "common/core/number_text.hpp"
#include "services/lamas/launch_command.hpp"
#include "tests/dds/support.hpp"
#include "tests/support/command_runner.hpp"

namespace lamas {
namespace {

using testing::JsonField;
using testing::LineCount;
using testing::ReadText;
using testing::RunCommand;
using testing::TempDir;

const std::string kLamas = LAMAS_BIN;
const std::string kProfiles = LAMAS_PROFILES_DIR;


// `lamas launch ARGS --out OUT` is refused with exit 2 and one line starting
// with `start`, and no role was started (no OUT/logs).
void ExpectLaunchRefusal(const std::string& args, const std::string& start) {
  TempDir dir;
  const std::string out = dir.path() + "/out";
  const auto r = RunCommand(kLamas + " launch --episodes 5 --quiet " + args + " --out " + out);
  EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.err;
  EXPECT_EQ(LineCount(r.err), 1) << args << "\n" << r.err;
  EXPECT_EQ(r.err.rfind(start, 0), 0u) << args << "\n" << r.err;
  EXPECT_EQ(r.out, "") << args;
  EXPECT_EQ(r.err.find('\x1b'), std::string::npos) << "colour codes in: " << r.err;
  EXPECT_FALSE(std::filesystem::exists(out + "/logs")) << args << ": a role was started";
}

TEST(LaunchCli, AnOutDirectoryThatCannotBeCreatedIsRefusedBeforeAnyProcessStarts) {
  TempDir dir;
  const std::string file = dir.path() + "/a-file";
  testing::WriteText(file, "x");
  const auto r = RunCommand(kLamas + " launch --episodes 5 --quiet --out " + file + "/out");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(r.err, "lamas: --out " + file + "/out: cannot create the directory: Not a directory\n");
}

TEST(LaunchCli, AMissingDdsProfileIsRefusedByTheLauncherNamingItsFlag) {
  ExpectLaunchRefusal("--dds-profile /nonexistent/p.xml",
                      "lamas: --dds-profile: DDS profile file '/nonexistent/p.xml' does not exist");
  ExpectLaunchRefusal("--profile /nonexistent/p.xml",  // the old name
                      "lamas: --dds-profile: DDS profile file '/nonexistent/p.xml' does not exist");
}

TEST(LaunchCli, ADdsProfileThatDoesNotParseIsOneLineWithoutFastDdsColourCodes) {
  TempDir dir;
  testing::WriteText(dir.path() + "/broken.xml", "<dds><profiles><participant");
  ExpectLaunchRefusal("--dds-profile " + dir.path() + "/broken.xml",
                      "lamas: --dds-profile: DDS profile file '" + dir.path() + "/broken.xml' does not parse");
}

TEST(LaunchCli, ADdsProfileWithoutTheParticipantProfileIsRefusedNamingIt) {
  TempDir dir;
  std::string xml = ReadText(kProfiles + "/loopback.xml");
  const std::string name = "profile_name=\"lamas_participant\"";
  ASSERT_NE(xml.find(name), std::string::npos);
  xml.replace(xml.find(name), name.size(), "profile_name=\"another_participant\"");
  testing::WriteText(dir.path() + "/other.xml", xml);
  ExpectLaunchRefusal("--dds-profile " + dir.path() + "/other.xml",
                      "lamas: --dds-profile: DDS profile file '" + dir.path() +
                          "/other.xml' has no participant profile 'lamas_participant'");
}

TEST(LaunchCli, ASecurityDirectoryWithoutTheKeysIsRefusedByTheLauncherNamingItsFlag) {
  TempDir dir;
  ExpectLaunchRefusal("--security " + dir.path(), "lamas: --security: " + dir.path() + "/identity_ca.pem does not exist");
  ExpectLaunchRefusal("--secure " + dir.path(), "lamas: --security: " + dir.path() + "/identity_ca.pem does not exist");
}

TEST(LaunchCli, ResumeOfADirectoryWithoutALaunchIsARefusal) {
  TempDir dir;
  const auto r = RunCommand(kLamas + " launch --resume " + dir.path());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(r.err, "lamas: --resume " + dir.path() + ": no launch to resume there (" + dir.path() +
                       "/launch.args is missing)\n");
  const auto more = RunCommand(kLamas + " launch --resume " + dir.path() + " --walkers 3");
  EXPECT_EQ(more.exit_code, 2) << more.err;
  EXPECT_EQ(more.err, "lamas: --resume takes the flags of the launch it continues; --walkers cannot be given again\n");
}

TEST(LaunchCli, ResumeOfAFinishedRunIsARefusalThatLeavesItsOutputs) {
  TempDir dir;
  const std::string domain = std::to_string(dds::testing::ProcessDomain());
  const auto run = RunCommand(kLamas + " launch --domain " + domain + " --walkers 1 --episodes 5 --quiet --out " + dir.path());
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const std::string summary = ReadText(dir.path() + "/summary.json");
  const auto r = RunCommand(kLamas + " launch --resume " + dir.path());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(r.err, "lamas: --resume " + dir.path() + ": the run there has finished (5 of 5 episodes); nothing to resume\n");
  EXPECT_EQ(ReadText(dir.path() + "/summary.json"), summary);
}

// Only a lockstep store logs steps between its full checkpoints; an async
// one writes full checkpoints only and leaves no (empty) step log beside them.
TEST(LaunchCli, OnlyALockstepRunKeepsAStepLogBesideTheCheckpoint) {
  const std::string domain = std::to_string(dds::testing::ProcessDomain());
  for (const std::string mode : {"lockstep", "async"}) {
    TempDir dir;
    const auto run = RunCommand(kLamas + " launch --domain " + domain + " --mode " + mode +
                                " --walkers 1 --episodes 5 --quiet --out " + dir.path());
    ASSERT_EQ(run.exit_code, 0) << run.err;
    EXPECT_TRUE(std::filesystem::exists(dir.path() + "/store.ckpt")) << mode;
    EXPECT_EQ(std::filesystem::exists(dir.path() + "/store.ckpt.steps"), mode == "lockstep")
        << mode;
  }
}

// The referee's command line in `lamas launch --dry-run ARGS`, and how many lines name --wait-walkers.
std::pair<std::string, int> DryRunReferee(const std::string& args) {
  const auto r = RunCommand(kLamas + " launch --dry-run " + args);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  std::string referee;
  int naming = 0;
  std::istringstream lines(r.out);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("lamas-referee ", 0) == 0) referee = line;
    naming += line.find("--wait-walkers") != std::string::npos ? 1 : 0;
  }
  EXPECT_FALSE(referee.empty()) << r.out;
  return {referee, naming};
}

TEST(LaunchCli, WaitWalkersReachesTheRefereeAloneAndOnlyWhenGiven) {
  const auto [waiting, naming] = DryRunReferee("--walkers 3 --wait-walkers 3");
  EXPECT_NE(waiting.find(" --wait-walkers 3"), std::string::npos) << waiting;
  EXPECT_EQ(naming, 1);
  const auto [by_default, none] = DryRunReferee("--walkers 3");
  EXPECT_EQ(by_default.find("--wait-walkers"), std::string::npos) << by_default;
  EXPECT_EQ(none, 0);
}

TEST(LaunchCli, StartGraceReachesTheRefereeOnlyWhenGiven) {
  EXPECT_NE(DryRunReferee("--start-grace 0.5").first.find(" --start-grace 0.5"), std::string::npos);
  EXPECT_EQ(DryRunReferee("").first.find("--start-grace"), std::string::npos);
}

// Issue 14: one store process per partition, each with its own checkpoint,
// and the referee told how many; it resumes from partition 0's checkpoint.
TEST(LaunchCli, StoresKStartsAStoreProcessPerPartition) {
  const auto r = RunCommand(kLamas + " launch --dry-run --stores 3 --out /o");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (int p = 0; p < 3; ++p) {
    const std::string store = "lamas-store --domain 0 --checkpoint /o/store-" + std::to_string(p) +
                              ".ckpt --partition " + std::to_string(p) + "/3";
    EXPECT_NE(r.out.find(store + "\n"), std::string::npos) << r.out;
  }
  const std::string referee = DryRunReferee("--stores 3 --out /o").first;
  EXPECT_NE(referee.find(" --stores 3"), std::string::npos) << referee;
  EXPECT_NE(referee.find(" --stores 3 --resume-from /o/store-0.ckpt --quiet"), std::string::npos) << referee;
}

// Async walkers yield the CPU to the step's critical path by default; lockstep
// walkers are on it and keep theirs; --walker-nice says otherwise in either mode.
TEST(LaunchCli, AsyncWalkersRunNicedByDefaultAndLockstepWalkersDoNot) {
  const auto walker_lines = [](const std::string& args) {
    const auto r = RunCommand(kLamas + " launch --dry-run --walkers 2 " + args);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    std::vector<std::string> lines;
    std::istringstream out(r.out);
    for (std::string line; std::getline(out, line);) {
      if (line.rfind("lamas-walker ", 0) == 0) lines.push_back(line);
    }
    EXPECT_EQ(lines.size(), 2u) << r.out;
    return lines;
  };
  for (const std::string& line : walker_lines("--mode async")) {
    EXPECT_NE(line.find(" --nice " + std::to_string(kAsyncWalkerNice)), std::string::npos) << line;
  }
  for (const std::string& line : walker_lines("--mode lockstep"))
    EXPECT_EQ(line.find("--nice"), std::string::npos) << line;
  for (const std::string& line : walker_lines("--mode async --walker-nice 0")) {
    EXPECT_EQ(line.find("--nice"), std::string::npos) << line;
  }
  for (const std::string& line : walker_lines("--mode lockstep --walker-nice 3")) {
    EXPECT_NE(line.find(" --nice 3"), std::string::npos) << line;
  }
  const auto refused = RunCommand(kLamas + " launch --dry-run --walker-nice 20");
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_NE(refused.err.find("--walker-nice"), std::string::npos) << refused.err;
}

// The store paces the walkers (--max-walker-lag) and must know their pace.
TEST(LaunchCli, TheWalkersLagAndPaceReachTheStoreAndTheLagIsRefusedBelowMinusOne) {
  const auto store_line = [](const std::string& args) {
    const auto r = RunCommand(kLamas + " launch --dry-run --walkers 2 " + args);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    std::istringstream out(r.out);
    for (std::string line; std::getline(out, line);) {
      if (line.rfind("lamas-store ", 0) == 0) return line;
    }
    ADD_FAILURE() << "no store in " << r.out;
    return std::string();
  };
  EXPECT_EQ(store_line("--mode async").find("--max-walker-lag"), std::string::npos)
      << "the default is the store's";
  EXPECT_NE(store_line("--mode async --max-walker-lag 3").find(" --max-walker-lag 3"),
            std::string::npos);
  EXPECT_NE(store_line("--mode async --max-walker-lag -1").find(" --max-walker-lag -1"),
            std::string::npos);
  EXPECT_NE(store_line("--mode async --walker-pace 2").find(" --walker-pace 2"), std::string::npos);
  const auto refused = RunCommand(kLamas + " launch --dry-run --max-walker-lag -2");
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_NE(refused.err.find("--max-walker-lag"), std::string::npos) << refused.err;
}

// Async: the summary says how many of the updates the steps call for the
// store applied, which is how a user learns whether the walkers kept up.
TEST(LaunchCli, AnAsyncSummarySaysHowManyOfTheStepsUpdatesTheStoreApplied) {
  TempDir dir;
  const std::string domain = std::to_string(dds::testing::ProcessDomain());
  const auto r =
      RunCommand(kLamas + " launch --domain " + domain +
                 " --mode async --walkers 1 --game gg1 --seed 4 --episodes 20 --out " + dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::size_t line = r.out.find("\napplied      ");
  ASSERT_NE(line, std::string::npos) << r.out;
  const std::string text = r.out.substr(line + 1, r.out.find('\n', line + 1) - line - 1);
  EXPECT_NE(text.find(" M updates the steps call for ("), std::string::npos) << text;
  const std::string summary = ReadText(dir.path() + "/summary.json");
  const double applied = std::stod(JsonField(summary, "store_applied"));
  const double called_for = std::stod(JsonField(summary, "la_updates"));
  ASSERT_GT(applied, 0.0) << summary;
  EXPECT_NE(text.find(" M of the " + RoundedText(called_for / 1e6, 3) + " M "), std::string::npos)
      << text;
  EXPECT_NE(text.find("(" + RoundedText(100.0 * applied / called_for, 3) + "%)"), std::string::npos)
      << text;
}

TEST(LaunchCli, WaitWalkersAboveTheLaunchedWalkersWarnsThatStepZeroWaitsForOthers) {
  const auto r = RunCommand(kLamas + " launch --dry-run --walkers 1 --wait-walkers 2");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "lamas launch: warning: --wait-walkers 2 with --walkers 1: step 0 waits for walkers started elsewhere\n");
}

TEST(LaunchCli, ANegativeWaitWalkersIsARefusal) {
  const auto r = RunCommand(kLamas + " launch --dry-run --wait-walkers -1");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("--wait-walkers"), std::string::npos) << r.err;
}

// Each role service refuses a number out of its flag's range in one line that
// names the bound (CLI11's own checks printed the limits of a double, 309 digits).
TEST(RoleServices, ANumberOutOfRangeIsOneLineNamingTheBoundAndExitCode2) {
  const std::string bin = std::filesystem::path(kLamas).parent_path().string();
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"lamas-store --checkpoint-every-steps -1", "--checkpoint-every-steps: must be >= 0, got -1"},
      {"lamas-store --full-checkpoint-every-steps 0",
       "--full-checkpoint-every-steps: must be > 0, got 0"},
      {"lamas-referee --retick-ms 0", "--retick-ms: must be > 0, got 0"},
      {"lamas-agent --agent -2", "--agent: must be >= 0, got -2"},
      {"lamas-walker --sweeps-per-step -1", "--sweeps-per-step: must be >= 0, got -1"},
      {"lamas-walker --nice 20", "--nice: must be in [0, 19], got 20"},
      {"lamas-walker --batch 3876", "--batch: must be in [8, 3875], got 3876"},
      {"lamas-walker --heartbeat-ms 5", "--heartbeat-ms: must be in [10, 1000], got 5"},
      {"lamas-store --max-walker-lag -2", "--max-walker-lag: must be >= -1, got -2"},
      {"lamas-store --walker-pace -0.5", "--walker-pace: must be >= 0, got -0.5"},
  };
  for (const auto& [command, refusal] : cases) {
    const std::string service = command.substr(0, command.find(' '));
    const auto r = RunCommand(bin + "/" + command);
    EXPECT_EQ(r.exit_code, 2) << command << "\n" << r.err;
    EXPECT_EQ(r.err, service + ": " + refusal + " (see " + service + " --help)\n") << command;
  }
}

// The referee waited for both walkers: they held groups from step 0, so the
// summary reports both as expected and present at once.
TEST(LaunchCli, ARunWithWaitWalkersStartsWithThatManyWalkersHoldingGroups) {
  const std::string domain = std::to_string(dds::testing::ProcessDomain());
  const auto r = RunCommand(kLamas + " launch --json --quiet --domain " + domain +
                            " --game gg1 --seed 6 --episodes 5 --walkers 2 --wait-walkers 2");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(JsonField(r.out, "walkers_expected"), "2");
  EXPECT_EQ(JsonField(r.out, "walkers_max"), "2");
}

TEST(LaunchCli, LaunchEndsWithAHumanSummaryOfTheNetworkedRun) {
  TempDir dir;
  const std::string domain = std::to_string(dds::testing::ProcessDomain());
  const std::string flags = " --game gg1 --seed 4 --episodes 20";
  const auto r = RunCommand(kLamas + " launch --domain " + domain + " --walkers 2" + flags + " --out " + dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.rfind("gg1, proposed: 1 run x 20 episodes, seed 4", 0), 0u) << r.out;
  for (const char* line : {"\nNash path    ", "95% CI", "\nto Nash      ", "\nNashConv     mean ", "\nspeed        ",
                           " M LA updates/s over DDS\n", "\nmemory       peak ", " processes)\n",
                           "\nnetwork      lockstep, ", " steps/s, agent round trip p50 ", " ms (p99 ",
                           "\ncpu          ", " s in 6 processes: ",
                           "\nwalkers      2 took part (2 asked for); restarts: none\n", "\ntable        sha256 ",
                           "\noutputs      "}) {
    EXPECT_NE(r.out.find(line), std::string::npos) << line << " in\n" << r.out;
  }
  EXPECT_NE(r.out.find("\noutputs      " + dir.path() + " (episodes.csv, summary.json"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("\napplied"), std::string::npos) << "lockstep applies every update:\n"
                                                        << r.out;
  // summary.json: every process's CPU seconds, the store's above zero (it applied every update).
  const std::string summary = ReadText(dir.path() + "/summary.json");
  std::size_t cpu_fields = 0;
  for (std::size_t at = summary.find("\"cpu_seconds\""); at != std::string::npos; at = summary.find("\"cpu_seconds\"", at + 1)) {
    ++cpu_fields;
  }
  EXPECT_EQ(cpu_fields, 6u) << summary;
  const std::size_t store = summary.find("\"cpu_seconds\"", summary.find("\"store\": {"));
  ASSERT_NE(store, std::string::npos) << summary;
  EXPECT_GT(std::stod(summary.substr(summary.find(':', store) + 1)), 0.0) << summary;
  const std::string sha = JsonField(RunCommand(kLamas + " train --runs 1 --json" + flags).out, "table_sha256");
  ASSERT_EQ(sha.size(), 64u);
  EXPECT_NE(r.out.find("\ntable        sha256 " + sha + "\n"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace lamas
