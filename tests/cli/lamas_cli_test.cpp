// Tests of the real `lamas` executable: flags, outputs, exit codes.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <sstream>

#include "tests/support/command_runner.hpp"

namespace lamas {
namespace {

using testing::JsonField;
using testing::LineCount;
using testing::ReadText;
using testing::RunCommand;
using testing::TempDir;

const std::string kLamas = LAMAS_BIN;
const std::string kExamples = LAMAS_EXAMPLES_DIR;
const std::string kDeploy = LAMAS_DEPLOY_DIR;

std::string WithoutWhitespace(std::string text) {
  text.erase(std::remove_if(text.begin(), text.end(), [](char c) { return c == ' ' || c == '\n'; }), text.end());
  return text;
}

// Runs `lamas ARGS` and expects exit code 2 and exactly `message` on stderr.
void ExpectRefusal(const std::string& args, const std::string& message) {
  const auto r = RunCommand(kLamas + " " + args);
  EXPECT_EQ(r.exit_code, 2) << args;
  EXPECT_EQ(r.err, message + "\n") << args;
}

TEST(LamasCli, UnknownFlagIsOneLineAndExitCodeTwo) {
  const auto r = RunCommand(kLamas + " train --no-such-flag 3");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(LineCount(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("no-such-flag"), std::string::npos) << r.err;
}

TEST(LamasCli, OutOfRangeParametersAreOneLineAndExitCodeTwo) {
  for (const char* flags : {"--a 0", "--a 1.5", "--K -1", "--episodes -3", "--runs 0", "--dummies 57",
                            "--dummies -2", "--dummy-mode sideways", "--b 2", "--game nowhere"}) {
    const auto r = RunCommand(kLamas + " train --episodes 1 " + flags);
    EXPECT_EQ(r.exit_code, 2) << flags << ": " << r.err;
    EXPECT_EQ(LineCount(r.err), 1) << flags << ": " << r.err;
  }
}

TEST(LamasCli, RangeErrorsAreInWordsNamingTheFlag) {
  ExpectRefusal("train --episodes 0", "lamas: --episodes must be >= 1, got 0");
  ExpectRefusal("train --runs 0", "lamas: --runs must be an integer >= 1, got 0");
  ExpectRefusal("train --threads -3", "lamas: --threads must be an integer >= 0, got -3");
  ExpectRefusal("train --a 0", "lamas: --a must be in (0, 1], got 0");
  ExpectRefusal("train --max-steps 0", "lamas: --max-steps must be >= 1, got 0");
  ExpectRefusal("train --episodes ten", "lamas: --episodes must be an integer, got 'ten'");
}

// The engine names its parameters; the CLI says which flag that is.
TEST(LamasCli, EngineParameterErrorsNameTheFlag) {
  ExpectRefusal("train --dummies 57",
                "lamas: --dummies must be between 0 and 56 (m - 1) for this game, or 'max'; got 57");
  ExpectRefusal("train --a 0.5 --epsilon 3 --scheme lrep", "lamas: --b must be in [0, 1], got 1.5");
}

TEST(LamasCli, SeedIsAnyUnsigned64BitIntegerAndNothingElse) {
  ExpectRefusal("train --seed -1", "lamas: --seed must be an integer in 0..18446744073709551615, got -1");
  ExpectRefusal("train --seed 99999999999999999999999",
                "lamas: --seed must be an integer in 0..18446744073709551615, got 99999999999999999999999");
  const auto r = RunCommand(kLamas + " train --episodes 1 --seed 18446744073709551615 --json --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(JsonField(r.out, "seed"), "18446744073709551615");
}

TEST(LamasCli, UnknownFlagsAndCommandsGetTheNearestSuggestion) {
  ExpectRefusal("train --episdoes 10",
                "lamas train: unknown flag --episdoes (did you mean --episodes?) (see lamas train --help)");
  ExpectRefusal("trian --episodes 3", "lamas: unknown command 'trian' (did you mean train?) (see lamas help)");
}

TEST(LamasCli, AFlagGivenTwiceIsRefusedInWords) {
  ExpectRefusal("train --episodes 3 --episodes 4",
                "lamas train: --episodes given 2 times; give it once");
  ExpectRefusal("launch --walkers 2 --walkers 0 --walkers 1",
                "lamas launch: --walkers given 3 times; give it once");
}

TEST(LamasCli, VersionAndHelpWork) {
  const auto version = RunCommand(kLamas + " --version");
  EXPECT_EQ(version.exit_code, 0);
  EXPECT_EQ(version.out.rfind("lamas ", 0), 0u) << version.out;
  const auto help = RunCommand(kLamas + " help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.out.find("train"), std::string::npos) << help.out;
  const auto train_help = RunCommand(kLamas + " help train");
  EXPECT_EQ(train_help.exit_code, 0);
  EXPECT_NE(train_help.out.find("--episodes"), std::string::npos) << train_help.out;
}

TEST(LamasCli, AFlagTheAlgorithmDoesNotReadGetsOneWarningLine) {
  const auto r = RunCommand(kLamas + " train --algorithm nash-q --dummies 3 --episodes 1 --quiet");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "lamas train: warning: --dummies has no effect with --algorithm nash-q (used by: stigmergy proposed)\n");
  const auto quiet = RunCommand(kLamas + " train --algorithm proposed --dummies 3 --episodes 1 --quiet");
  EXPECT_EQ(quiet.err, "");
}

TEST(LamasCli, AnOutDirectoryThatCannotBeWrittenIsRefusedBeforeAnyCompute) {
  TempDir dir;
  const std::string file = dir.path() + "/a-file";
  testing::WriteText(file, "x");
  // 10^8 episodes would take hours: the refusal must come first.
  const auto r = RunCommand(kLamas + " train --episodes 100000000 --quiet --out " + file + "/out");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(LineCount(r.err), 1) << r.err;
  EXPECT_EQ(r.err.rfind("lamas: --out " + file + "/out: cannot create the directory", 0), 0u) << r.err;
}

TEST(LamasCli, TrainEndsWithAHumanSummary) {
  TempDir dir;
  const auto r = RunCommand(kLamas + " train --game gg1 --episodes 30 --runs 4 --seed 2 --out " + dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.rfind("gg1, proposed: 4 runs x 30 episodes, seed 2", 0), 0u) << r.out;
  for (const char* line : {"\nNash path    ", "95% CI", "\nto Nash      ", "\nNashConv     mean ", "\nspeed        ",
                           "\nmemory       peak ", "\noutputs      " }) {
    EXPECT_NE(r.out.find(line), std::string::npos) << line << " in\n" << r.out;
  }
  EXPECT_NE(r.out.find(dir.path()), std::string::npos) << r.out;
}

TEST(LamasCli, ReproduceEndsWithAHumanSummaryOfThePapersSettingPerGame) {
  TempDir dir;
  const auto r = RunCommand(kLamas + " reproduce --experiment 7 --scale quick --out " + dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.rfind("Experiment 7, quick scale: 10 runs x 1000 episodes per curve, ", 0), 0u) << r.out;
  for (const char* line : {"\nverdicts     GG1: ", "; GG2: ", "\nGG1, the paper's setting (proposed, ",
                           "\nGG2, the paper's setting (proposed, ", "\nNash path    ", "95% CI", "\nto Nash      ",
                           "\nNashConv     mean ", "\nspeed        ", " CPU s on ", "\nmemory       peak ",
                           "\noutputs      "}) {
    EXPECT_NE(r.out.find(line), std::string::npos) << line << " in\n" << r.out;
  }
  EXPECT_NE(r.out.find("\noutputs      " + dir.path() + " (report.md, summary.json"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("e-"), std::string::npos) << "no rounding noise: " << r.out;
}

TEST(LamasCli, JsonWritesParametersAsGivenAndSummaryJsonIsIndented) {
  TempDir dir;
  const auto r = RunCommand(kLamas + " train --episodes 5 --a 0.05 --K 0.3 --quiet --json --out " + dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\"a\":0.05,"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"K\":0.3,"), std::string::npos) << r.out;
  EXPECT_EQ(LineCount(r.out), 1);
  const std::string file = ReadText(dir.path() + "/summary.json");
  EXPECT_NE(file.find("\n  \"runs\": 1,\n"), std::string::npos) << file;
  EXPECT_NE(file.find("\n    \"a\": 0.05,\n"), std::string::npos) << file;
}

// SIGINT and SIGTERM stop the runs between episodes; the finished runs 0..k-1
// are written and the message says how many. The signal is sent once the
// process has its handler (SigCgt in /proc), so it cannot kill it outright, and
// has computed for half a second of CPU time (utime + stime in /proc), so that
// runs have finished.
void ExpectInterruptKeepsFinishedRuns(const std::string& signal, int code) {
  TempDir dir;
  const std::string out = dir.path() + "/out";
  const auto r = RunCommand(
      "( " + kLamas + " train --game gg1 --episodes 1 --runs 1000000 --threads 1 --quiet --out " + out +
      " & pid=$!; while kill -0 $pid 2>/dev/null && "
      "[ $(( 0x$(awk '/^SigCgt/ {print $2}' /proc/$pid/status) & 0x4002 )) -ne 16386 ]; do :; done; "
      "while kill -0 $pid 2>/dev/null && [ $(awk '{print $14 + $15}' /proc/$pid/stat) -lt 50 ]; do :; done; "
      "kill -" + signal + " $pid; wait $pid )");
  EXPECT_EQ(r.exit_code, code) << r.err;
  EXPECT_EQ(LineCount(r.err), 1) << r.err;
  const std::string prefix = "lamas train: interrupted by SIG" + signal + "; ";
  ASSERT_EQ(r.err.rfind(prefix, 0), 0u) << r.err;
  if (r.err == prefix + "no run had finished, nothing written\n") return;
  const std::string runs = JsonField(ReadText(out + "/summary.json"), "runs");
  EXPECT_EQ(r.err, prefix + "the " + runs + " finished runs (0-" + std::to_string(std::stoi(runs) - 1) +
                       " of 1000000) are written to " + out + "\n");
  EXPECT_EQ(LineCount(ReadText(out + "/episodes.csv")), 1 + std::stoi(runs));
  EXPECT_EQ(JsonField(ReadText(out + "/summary.json"), "interrupted"), "true");
}

TEST(LamasCli, SigintOfTrainWritesTheFinishedRunsAndExits130) { ExpectInterruptKeepsFinishedRuns("INT", 130); }
TEST(LamasCli, SigtermOfTrainWritesTheFinishedRunsAndExits143) { ExpectInterruptKeepsFinishedRuns("TERM", 143); }

TEST(LamasCli, LaunchTakesTheSameNodeFlagsAsTheServicesAndWarnsAboutIgnoredOnes) {
  const auto r = RunCommand(kLamas + " launch --dry-run --walkers 1 --dds-profile /x.xml --max-staleness 2");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "lamas launch: warning: --max-staleness has no effect with --mode lockstep\n");
  EXPECT_NE(r.out.find("--dds-profile /x.xml"), std::string::npos) << r.out;
  const auto alias = RunCommand(kLamas + " launch --dry-run --walkers 1 --profile /x.xml --max-staleness 2");
  EXPECT_EQ(alias.out, r.out);
}

// A profile file the user named that is missing or broken is a refusal (exit
// 2, naming the flag), found before any DDS entity is created.
TEST(LamasCli, AMissingOrBrokenDdsProfileIsARefusalNamingTheFlag) {
  const std::string walker = std::filesystem::path(kLamas).parent_path().string() + "/lamas-walker";
  const auto missing = RunCommand(walker + " --domain 0 --dds-profile /nonexistent/p.xml");
  EXPECT_EQ(missing.exit_code, 2) << missing.err;
  EXPECT_EQ(missing.err, "lamas-walker: --dds-profile: DDS profile file '/nonexistent/p.xml' does not exist\n");
  TempDir dir;
  testing::WriteText(dir.path() + "/broken.xml", "<profiles><participant");
  const auto broken = RunCommand(walker + " --domain 0 --dds-profile " + dir.path() + "/broken.xml");
  EXPECT_EQ(broken.exit_code, 2) << broken.err;
  EXPECT_NE(broken.err.find("lamas-walker: --dds-profile: DDS profile file '"), std::string::npos) << broken.err;
  EXPECT_NE(broken.err.find("' does not parse"), std::string::npos) << broken.err;
}

TEST(LamasCli, BrokenGameFileIsOneLineNamingTheFileAndExitCodeTwo) {
  TempDir dir;
  const std::string path = dir.path() + "/broken.textproto";
  testing::WriteText(path, "name: \"x\"\nnum_agents: 2\nstates { name: \"s\" terminal: fals }\n");
  const auto r = RunCommand(kLamas + " train --episodes 1 --game " + path);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(LineCount(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("broken.textproto"), std::string::npos) << r.err;
}

TEST(LamasCli, TrainWritesEpisodesSummaryAndPolicy) {
  TempDir dir;
  const auto r = RunCommand(kLamas + " train --game gg1 --episodes 20 --runs 2 --seed 1 --out " + dir.path() +
                     " --json --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(JsonField(r.out, "runs"), "2");
  EXPECT_EQ(JsonField(r.out, "table_sha256").size(), 64u);
  const std::string csv = ReadText(dir.path() + "/episodes.csv");
  EXPECT_EQ(LineCount(csv), 1 + 2 * 20);
  EXPECT_EQ(WithoutWhitespace(ReadText(dir.path() + "/summary.json")), WithoutWhitespace(r.out));
  EXPECT_NE(ReadText(dir.path() + "/policy.txt").find("state (0 2)"), std::string::npos);
  const auto evaluate = RunCommand(kLamas + " evaluate --game gg1 --json --policy " + dir.path() + "/policy.tsv");
  ASSERT_EQ(evaluate.exit_code, 0) << evaluate.err;
  EXPECT_FALSE(JsonField(evaluate.out, "nashconv").empty());
}

// glibc picks log2 and pow by the CPU at load time (FMA or not); GLIBC_TUNABLES
// hides FMA and AVX2 from it, as on an older CPU. The results go through
// portable_math.hpp, so the table must not change.
TEST(LamasCli, TableHashIsTheSameWhenGlibcMayNotUseFmaOrAvx2) {
  const std::string hide = "GLIBC_TUNABLES=glibc.cpu.hwcaps=-FMA,-AVX2 ";
  const auto probe = RunCommand(std::string(LAMAS_LIBM_PROBE));
  const auto probe_hidden = RunCommand(hide + LAMAS_LIBM_PROBE);
  ASSERT_EQ(probe.exit_code, 0) << probe.err;
  ASSERT_EQ(probe_hidden.exit_code, 0) << probe_hidden.err;
  if (probe.out == probe_hidden.out) {
    GTEST_SKIP() << "glibc computes the same log2 and pow with FMA and AVX2 hidden: no FMA on this CPU";
  }
  TempDir plain;
  TempDir hidden;
  const std::string train = kLamas + " train --game gg1 --algorithm proposed --dummies max --episodes 300 --runs 3 "
                                     "--threads 1 --seed 3 --K 1.5 --quiet --out ";
  ASSERT_EQ(RunCommand(train + plain.path()).exit_code, 0);
  ASSERT_EQ(RunCommand(hide + train + hidden.path()).exit_code, 0);
  const std::string hash = JsonField(ReadText(plain.path() + "/summary.json"), "table_sha256");
  ASSERT_EQ(hash.size(), 64u);
  EXPECT_EQ(JsonField(ReadText(hidden.path() + "/summary.json"), "table_sha256"), hash);
  EXPECT_EQ(ReadText(hidden.path() + "/episodes.csv"), ReadText(plain.path() + "/episodes.csv"));
}

TEST(LamasCli, OutputsAreByteIdenticalForOneAndTwoThreads) {
  TempDir one;
  TempDir two;
  const std::string common = kLamas + " train --game gg1 --episodes 30 --runs 4 --seed 5 --quiet --out ";
  ASSERT_EQ(RunCommand(common + one.path() + " --threads 1").exit_code, 0);
  ASSERT_EQ(RunCommand(common + two.path() + " --threads 2").exit_code, 0);
  EXPECT_EQ(ReadText(one.path() + "/episodes.csv"), ReadText(two.path() + "/episodes.csv"));
  EXPECT_EQ(ReadText(one.path() + "/policy.tsv"), ReadText(two.path() + "/policy.tsv"));
  EXPECT_EQ(JsonField(ReadText(one.path() + "/summary.json"), "table_sha256"),
            JsonField(ReadText(two.path() + "/summary.json"), "table_sha256"));
}

// summary.json without the fields that measure the machine or say how many
// threads ran: every other line (figures, table_sha256, config) must be equal.
std::string SummaryWithoutTimings(const std::string& json) {
  std::istringstream lines(json);
  std::string kept;
  for (std::string line; std::getline(lines, line);) {
    bool timing = false;
    for (const char* key : {"\"threads\"", "\"threads_per_run\"", "\"wall_seconds\"", "\"la_updates_per_second\"",
                            "\"peak_rss_bytes\""}) {
      timing = timing || line.find(key) != std::string::npos;
    }
    if (!timing) kept += line + "\n";
  }
  return kept;
}

// The open 8x8 grid's 4,031 dummy groups are enough for the default threshold
// to split every step over the threads asked.
TEST(LamasCli, OutputsAreByteIdenticalForOneTwoAndThreeThreadsPerRunAloneAndWithThreads) {
  TempDir one;
  TempDir two;
  TempDir three_by_two;
  const std::string common = kLamas + " train --game " + kDeploy +
                             "/open8x8.grid --episodes 2 --max-steps 30 --runs 3 --seed 4 --quiet --out ";
  ASSERT_EQ(RunCommand(common + one.path() + " --threads 1").exit_code, 0);
  ASSERT_EQ(RunCommand(common + two.path() + " --threads 1 --threads-per-run 2").exit_code, 0);
  ASSERT_EQ(RunCommand(common + three_by_two.path() + " --threads 2 --threads-per-run 3").exit_code, 0);
  for (const TempDir* other : {&two, &three_by_two}) {
    for (const char* file : {"/episodes.csv", "/policy.tsv", "/policy.txt"}) {
      EXPECT_EQ(ReadText(one.path() + file), ReadText(other->path() + file)) << file;
    }
    const std::string summary = ReadText(one.path() + "/summary.json");
    EXPECT_EQ(SummaryWithoutTimings(summary), SummaryWithoutTimings(ReadText(other->path() + "/summary.json")));
    EXPECT_EQ(JsonField(summary, "table_sha256").size(), 64u);
  }
  EXPECT_EQ(JsonField(ReadText(two.path() + "/summary.json"), "threads_per_run"), "2");
}

TEST(LamasCli, ThreadsTimesThreadsPerRunAboveTheLimitIsAUsageErrorNamingBothFlags) {
  ExpectRefusal("train --threads 200 --threads-per-run 2", "lamas: --threads x --threads-per-run must be at most 256, got 200 x 2");
  ExpectRefusal("train --threads 1 --threads-per-run 257", "lamas: --threads x --threads-per-run must be at most 256, got 1 x 257");
  ExpectRefusal("train --threads-per-run 0", "lamas: --threads-per-run must be an integer >= 1, got 0");
}

TEST(LamasCli, Gg1FileAndBuiltInGiveIdenticalRuns) {
  TempDir file_run;
  TempDir builtin_run;
  const std::string common = " --episodes 50 --runs 2 --seed 3 --quiet --out ";
  ASSERT_EQ(RunCommand(kLamas + " train --game " + kExamples + "/gg1.textproto" + common + file_run.path()).exit_code, 0);
  ASSERT_EQ(RunCommand(kLamas + " train --game gg1" + common + builtin_run.path()).exit_code, 0);
  EXPECT_EQ(ReadText(file_run.path() + "/episodes.csv"), ReadText(builtin_run.path() + "/episodes.csv"));
  EXPECT_EQ(JsonField(ReadText(file_run.path() + "/summary.json"), "table_sha256"),
            JsonField(ReadText(builtin_run.path() + "/summary.json"), "table_sha256"));
}

TEST(LamasCli, GamesListsTheBuiltInsWithTheirSizes) {
  const auto r = RunCommand(kLamas + " games");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("gg1"), std::string::npos);
  EXPECT_NE(r.out.find("57"), std::string::npos);
  EXPECT_NE(r.out.find("424"), std::string::npos);
  EXPECT_NE(r.out.find("382"), std::string::npos);
  const auto d = RunCommand(kLamas + " describe --game gg2");
  ASSERT_EQ(d.exit_code, 0) << d.err;
  EXPECT_NE(d.out.find("states 73, non-terminal 56"), std::string::npos) << d.out;
}

TEST(LamasCli, GamesAndDescribeCountTheSameStatesAndSayWhichTheyAre) {
  const auto g = RunCommand(kLamas + " games");
  ASSERT_EQ(g.exit_code, 0) << g.err;
  EXPECT_NE(g.out.find("states  non-terminal"), std::string::npos) << g.out;
  EXPECT_NE(g.out.find("gg1           2       74      57"), std::string::npos) << g.out;
  EXPECT_NE(g.out.find("non-terminal: those where the agents act"), std::string::npos) << g.out;
  const auto d = RunCommand(kLamas + " describe --game gg1");
  ASSERT_EQ(d.exit_code, 0) << d.err;
  EXPECT_NE(d.out.find("states 74, non-terminal 57"), std::string::npos) << d.out;
}

TEST(LamasCli, DescribeAndPolicyTxtBoardsHaveALegend) {
  const auto d = RunCommand(kLamas + " describe --game gg2");
  ASSERT_EQ(d.exit_code, 0) << d.err;
  EXPECT_NE(d.out.find("legend: 1, 2 agents; a, b their goals (a is agent 1's); + a shared goal"),
            std::string::npos) << d.out;
  EXPECT_NE(d.out.find("^ barrier"), std::string::npos) << d.out;
  TempDir dir;
  ASSERT_EQ(RunCommand(kLamas + " train --game gg2 --episodes 5 --quiet --out " + dir.path()).exit_code, 0);
  const std::string policy = ReadText(dir.path() + "/policy.txt");
  EXPECT_NE(policy.find("legend: a digit is an agent whose greedy path"), std::string::npos) << policy;
  EXPECT_NE(policy.find("Every state:\n\nlegend: 1, 2 agents"), std::string::npos) << policy;
}

TEST(LamasCli, PolicyTxtOfALargeGameDrawsTheFirstBoardsAndFullDrawsThemAll) {
  TempDir dir;
  const std::string game = std::string(LAMAS_EXAMPLES_DIR) + "/corridor5x5.grid";
  ASSERT_EQ(RunCommand(kLamas + " train --game " + game + " --episodes 2 --quiet --out " + dir.path()).exit_code, 0);
  const std::string bounded = ReadText(dir.path() + "/policy.txt");
  EXPECT_NE(bounded.find("more states: policy.tsv has every state's actions"), std::string::npos) << bounded.size();
  std::size_t boards = 0;
  for (std::size_t at = bounded.find("\nstate "); at != std::string::npos; at = bounded.find("\nstate ", at + 1)) ++boards;
  EXPECT_EQ(boards, 64u);
  ASSERT_EQ(RunCommand(kLamas + " train --game " + game + " --episodes 2 --quiet --full --out " + dir.path()).exit_code,
            0);
  const std::string full = ReadText(dir.path() + "/policy.txt");
  EXPECT_EQ(full.find("more states:"), std::string::npos);
  EXPECT_GT(full.size(), bounded.size());
}

// issue 9, Build 6: the JSON figures, the in-process table, exit codes.
TEST(LamasCli, SimulateWithoutFaultsEndsWithLamasTrainsTableAndPrintsItsFigures) {
  const auto sim = RunCommand(kLamas + " simulate --game gg1 --mode lockstep --faults none --schedules 1 --seed 3 --json");
  ASSERT_EQ(sim.exit_code, 0) << sim.err;
  TempDir dir;
  const auto train = RunCommand(kLamas + " train --game gg1 --runs 1 --episodes 50 --seed 3 --quiet --json --out " +
                                dir.path());
  ASSERT_EQ(train.exit_code, 0) << train.err;
  ASSERT_FALSE(JsonField(train.out, "table_sha256").empty());
  EXPECT_EQ(JsonField(sim.out, "table_sha256"), JsonField(train.out, "table_sha256")) << sim.out;
  for (const char* key : {"schedules", "passed", "failed", "simulated_seconds", "wall_seconds", "schedules_per_second"}) {
    EXPECT_FALSE(JsonField(sim.out, key).empty()) << key << ": " << sim.out;
  }
  EXPECT_EQ(JsonField(sim.out, "passed"), "1");
  EXPECT_NE(sim.out.find("\"failing_seeds\":[]"), std::string::npos) << sim.out;
}

TEST(LamasCli, SimulateUnderAllFaultsPassesAndCountsTheFaultsByKind) {
  const auto r = RunCommand(kLamas + " simulate --game gg1 --mode async --faults all --schedules 5 --episodes 10 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(JsonField(r.out, "passed"), "5") << r.out;
  for (const char* kind : {"delayed", "dropped", "duplicated", "reordered", "partitions", "crashes", "restarts", "joins",
                           "leaves"}) {
    EXPECT_NE(r.out.find(std::string("\"") + kind + "\":"), std::string::npos) << kind << ": " << r.out;
  }
  EXPECT_NE(JsonField(r.out, "crashes"), "0") << r.out;
}

TEST(LamasCli, SimulateRefusesBadInputWithOneLineAndExitCode2) {
  for (const char* flags : {"--schedules 0", "--faults sometimes", "--mode sideways", "--walkers -1", "--max-staleness -1"}) {
    const auto r = RunCommand(kLamas + " simulate " + flags);
    EXPECT_EQ(r.exit_code, 2) << flags << ": " << r.err;
    EXPECT_EQ(LineCount(r.err), 1) << flags << ": " << r.err;
  }
  EXPECT_EQ(RunCommand(kLamas + " simulate --max-staleness -1").err,
            "lamas simulate: --max-staleness must be >= 0, got -1\n");
}

TEST(LamasCli, EvaluateRejectsAPolicyFromAnotherGame) {
  TempDir dir;
  ASSERT_EQ(RunCommand(kLamas + " train --game gg1 --episodes 5 --quiet --out " + dir.path()).exit_code, 0);
  const auto r = RunCommand(kLamas + " evaluate --game gg2 --policy " + dir.path() + "/policy.tsv");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(LineCount(r.err), 1) << r.err;
}

}  // namespace
}  // namespace lamas
