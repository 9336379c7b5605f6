// What `lamas launch` forwards of a role's error, when it warns about this
// host's socket buffers, and the flags it keeps for --resume, in process.
#include "services/lamas/launch_checks.hpp"

#include <gtest/gtest.h>

#include "common/automata/probability_table.hpp"
#include "common/dds/socket_buffers.hpp"
#include "common/games/registry.hpp"
#include "common/protocol/shard_view.hpp"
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

// The warning reads the game's table, the default profile's request (16 MiB)
// and this host's kernel limits: GG1's 3.5 kB always fits; the 24x24 grid's
// 20.9 MB fits only where the kernel grants 2 x 16 MiB (not with this machine's
// 4 MiB rmem_max, nor a stock kernel's 208 KiB), and then the warning names it.
TEST(LaunchChecks, TheSocketBufferWarningComesExactlyWhenTheWholeTableWouldNotFitThisHost) {
  const std::optional<dds::KernelSocketLimits> limits = dds::ReadKernelSocketLimits();
  if (!limits) GTEST_SKIP() << "no /proc/sys/net/core here";
  EXPECT_EQ(SocketBufferWarning(*LoadGame("gg1"), ""), std::nullopt);
  const GamePtr large = LoadGame(LAMAS_DEPLOY_DIR "/open24x24.grid");
  const ProbabilityTable table(*large);
  const std::uint64_t bytes =
      protocol::ShardPayloadBytes(table.num_automata(), table.num_probabilities());
  const bool fits = bytes <= dds::GrantedReceiveBuffer(std::uint64_t{16} << 20, *limits);
  const std::optional<std::string> warning = SocketBufferWarning(*large, "");
  EXPECT_EQ(warning.has_value(), !fits);
  if (warning) {
    EXPECT_NE(warning->find("the whole table, 20.9 MB"), std::string::npos) << *warning;
  }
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
