// What `lamas launch` forwards of a role's error, and the flags it keeps for
// --resume, in process.
#include <gtest/gtest.h>

#include "services/lamas/launch_checks.hpp"
#include "services/lamas/launch_resume.hpp"
#include "tests/support/command_runner.hpp"

namespace lamas {
namespace {

TEST(LaunchChecks, ForwardedRoleLinesLoseFastDdsColourCodes) {
  // A line as Fast DDS 2.9 prints it on a terminal.
  const std::string fast_dds =
      "\x1b[37;1m2026-12-18 14:20:42.573 \x1b[31;1m[\x1b[37;1mXMLPARSER\x1b[31;1m Error] \x1b[37mError opening "
      "'p.xml'\x1b[34;1m -> Function \x1b[36mloadXML\x1b[m";
  EXPECT_EQ(StripTerminalCodes(fast_dds), "2026-12-18 14:20:42.573 [XMLPARSER Error] Error opening 'p.xml' -> Function loadXML");
  EXPECT_EQ(StripTerminalCodes("plain: no codes"), "plain: no codes");
  EXPECT_EQ(StripTerminalCodes("cut \x1b[31"), "cut ");
}

TEST(LaunchChecks, TheLastLineOfARoleLogIsForwardedWithoutColourCodes) {
  testing::TempDir dir;
  const std::string log = dir.path() + "/agent-0.log";
  testing::WriteText(log, "first\n\x1b[31;1mlamas-agent: --dds-profile: no\x1b[m\n\n");
  EXPECT_EQ(RoleErrorLine(log), "lamas-agent: --dds-profile: no");
  EXPECT_EQ(RoleErrorLine(dir.path() + "/missing.log"), "");
}

TEST(LaunchResume, TheFlagsKeptForResumeAreThoseGivenWithoutTheOutputDirectory) {
  CLI::App app;
  std::string out, profile, security;
  int walkers = 2;
  bool quiet = false;
  app.add_option("--out", out);
  app.add_option("--walkers", walkers);
  app.add_option("--dds-profile,--profile", profile);
  app.add_option("--security,--secure", security)->expected(0, 1);
  app.add_flag("--quiet", quiet);
  app.parse("--out o --walkers 3 --profile p.xml --secure --quiet", false);
  EXPECT_EQ(GivenLaunchArgs(app),
            (std::vector<std::string>{"--walkers", "3", "--dds-profile", "p.xml", "--security", "--quiet"}));
}

}  // namespace
}  // namespace lamas
