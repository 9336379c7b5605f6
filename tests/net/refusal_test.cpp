// Agents and walkers need only the domain: they take the run from the
// referee's GameSpec and refuse, with exit code 2 and a one-line message, a
// run whose protocol version or game hash they do not match (issue 4, Contract).
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <thread>

#include "common/dds/writer.hpp"
#include "common/games/registry.hpp"
#include "common/protocol/run_spec.hpp"
#include "tests/net/net_support.hpp"

namespace lamas::protocol {}
namespace lamas::net::testing {
using namespace lamas::protocol;  // NOLINT: the roles are built on the protocol core
namespace {

using namespace std::chrono_literals;

// Starts agent 0 and a walker, which must both refuse the run with `message`.
void ExpectAgentAndWalkerRefuse(Topology& t, const std::vector<std::string>& extra, const std::string& message) {
  t.start_agents(1, extra);
  t.start_walker("w0", extra);
  for (const std::string name : {"agent-0", "w0"}) {
    EXPECT_EQ(t.wait(name, 30s), 2) << name << ": " << t.log(name);
    const std::string log = t.log(name);
    EXPECT_NE(log.find(message), std::string::npos) << name << ": " << log;
    EXPECT_EQ(std::count(log.begin(), log.end(), '\n'), 1) << "one line: " << log;
  }
}

TEST(GameSpecRefusal, AgentAndWalkerExpectingAnotherGameRefuseTheRefereesGame) {
  Topology t;
  t.start_referee({"--game", "gg1", "--episodes", "5", "--startup-timeout", "30"});
  const std::string gg2 = PayloadHash(EncodeGame(*LoadGame("gg2")));
  ExpectAgentAndWalkerRefuse(t, {"--expect-game-hash", gg2}, "plays game 'gg1' with hash ");
  EXPECT_NE(t.log("w0").find("not the expected " + gg2), std::string::npos);
}

// A referee of another build: the GameSpec sample of a real run, with one field changed.
wire::GameSpec Gg1GameSpec() {
  RunConfig config;
  config.episodes = 5;
  return ToGameSpec(MakeRunSpec(LoadGame("gg1"), config, 1, RunMode::kLockstep, FreshRunId()));
}

TEST(GameSpecRefusal, AgentAndWalkerRefuseAnotherProtocolVersion) {
  Topology t;
  NetNode referee(NodeOn(t.domain()));
  dds::Writer<wire::GameSpec> writer(referee.game_spec);
  wire::GameSpec spec = Gg1GameSpec();
  spec.protocol_version(spec.protocol_version() + 1);
  writer.write(spec);
  ExpectAgentAndWalkerRefuse(t, {}, "protocol version " + std::to_string(spec.protocol_version()));
}

TEST(GameSpecRefusal, AgentAndWalkerRefuseAGameHashThatIsNotTheGamesSha256) {
  Topology t;
  NetNode referee(NodeOn(t.domain()));
  dds::Writer<wire::GameSpec> writer(referee.game_spec);
  wire::GameSpec spec = Gg1GameSpec();
  spec.game_hash(PayloadHash(EncodeGame(*LoadGame("gg2"))));
  writer.write(spec);
  ExpectAgentAndWalkerRefuse(t, {}, "is not the SHA-256 of the game definition");
}

// The niceness of process `pid`, or -100 when it cannot be read.
int NicenessOf(pid_t pid) {
  errno = 0;
  const int nice = ::getpriority(PRIO_PROCESS, static_cast<id_t>(pid));
  return nice == -1 && errno != 0 ? -100 : nice;
}

// `lamas-walker --nice N` lowers its own CPU priority as it starts, before it
// has a run (lamas launch passes it to async walkers, kAsyncWalkerNice).
TEST(WalkerPriority, NiceLowersTheWalkersCpuPriorityByNAsItStarts) {
  Topology t;
  const int own = NicenessOf(::getpid());
  ASSERT_GE(own, 0);
  const int expected = std::min(19, own + 7);
  t.start_walker("w-nice", {"--nice", "7"});
  t.start_walker("w-plain");
  const pid_t niced = t.group().pid_of("w-nice");
  const auto deadline = std::chrono::steady_clock::now() + 20s;
  int seen = NicenessOf(niced);
  while (seen != expected && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::yield();
    seen = NicenessOf(niced);
  }
  EXPECT_EQ(seen, expected) << t.log("w-nice");
  EXPECT_EQ(NicenessOf(t.group().pid_of("w-plain")), own);
}

}  // namespace
}  // namespace lamas::net::testing
