// Tests of the real `lamas` executable: flags, outputs, exit codes.
#include <gtest/gtest.h>

#include <filesystem>

#include "tests/support/command_runner.hpp"

namespace lamas {
namespace {

using testing::JsonField;
using testing::ReadText;
using testing::RunCommand;
using testing::TempDir;

const std::string kLamas = LAMAS_BIN;
const std::string kExamples = LAMAS_EXAMPLES_DIR;

int LineCount(const std::string& text) {
  return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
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
  EXPECT_EQ(ReadText(dir.path() + "/summary.json"), r.out);
  EXPECT_NE(ReadText(dir.path() + "/policy.txt").find("state (0 2)"), std::string::npos);
  const auto evaluate = RunCommand(kLamas + " evaluate --game gg1 --json --policy " + dir.path() + "/policy.tsv");
  ASSERT_EQ(evaluate.exit_code, 0) << evaluate.err;
  EXPECT_FALSE(JsonField(evaluate.out, "nashconv").empty());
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
  EXPECT_NE(d.out.find("56 non-terminal"), std::string::npos) << d.out;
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
