// The networked system across hosts (issue 4, Tests): the test builds four
// "hosts" as network namespaces joined by veth pairs to a bridge
// (scripts/netns_up.sh, 10.77.0.0/24), each with a /dev/shm of its own
// (scripts/netns_exec.sh), and runs the Discovery Server, the referee and the
// store on h0, a walker on h1 and on h2, and the agents on h3, all with
// deploy/profiles/discovery-server.xml. Every process and namespace is removed
// when the test ends, also when it fails (RAII below).
#include <gtest/gtest.h>

#include <unistd.h>

#include <regex>
#include <thread>

#include "tests/net/net_support.hpp"

namespace lamas::protocol {}
namespace lamas::net::testing {
using namespace lamas::protocol;  // NOLINT: the roles are built on the protocol core
namespace {

using namespace std::chrono_literals;
using lamas::testing::JsonField;
using lamas::testing::RunCommand;

const std::string kScripts = std::string(LAMAS_SOURCE_DIR) + "/scripts/";
const std::string kProfile = std::string(LAMAS_SOURCE_DIR) + "/deploy/profiles/discovery-server.xml";
const std::string kServer = "10.77.0.1:11811";
constexpr int kSeed = 41;

bool NetnsAvailable() { return ::geteuid() == 0 && RunCommand("ip netns list").exit_code == 0; }

// The namespaces of one test; deleted by the destructor.
class Hosts {
 public:
  Hosts() : prefix_("lm" + std::to_string(::getpid() % 100000)) {
    const auto r = RunCommand(kScripts + "netns_up.sh " + prefix_ + " 4");
    ok_ = r.exit_code == 0;
    error_ = r.err;
  }
  ~Hosts() { RunCommand(kScripts + "netns_down.sh " + prefix_); }
  Hosts(const Hosts&) = delete;
  Hosts& operator=(const Hosts&) = delete;

  bool ok() const { return ok_; }
  const std::string& error() const { return error_; }
  const std::string& prefix() const { return prefix_; }
  void set_link(int host, bool up) const {
    ASSERT_EQ(RunCommand("ip -n " + prefix_ + "-h" + std::to_string(host) + " link set eth0 " +
                         (up ? "up" : "down")).exit_code, 0);
  }

 private:
  std::string prefix_;
  bool ok_ = false;
  std::string error_;
};

// Processes on the hosts; members end in reverse order: processes, then
// their logs and /dev/shm directories, then the namespaces.
class MultiHostRun {
 public:
  bool ok() const { return hosts_.ok(); }
  const Hosts& hosts() const { return hosts_; }

  // Runs `argv` on host `host` as `name`.
  void start_on(int host, const std::string& name, const std::vector<std::string>& argv) {
    std::vector<std::string> full = {hosts_.prefix(), std::to_string(host),
                                     dir_.path() + "/shm-h" + std::to_string(host), "env",
                                     "ROS_DISCOVERY_SERVER=" + kServer};
    full.insert(full.end(), argv.begin(), argv.end());
    group_.start(name, kScripts + "netns_exec.sh", full, dir_.path() + "/" + name + ".log");
  }
  // A lamas service (or `lamas <subcommand>`) on the discovery-server profile.
  void start_lamas(int host, const std::string& name, std::vector<std::string> program, std::vector<std::string> args) {
    program[0] = Bin(program[0]);
    program.insert(program.end(), {"--domain", std::to_string(Domain()), "--dds-profile", kProfile});
    program.insert(program.end(), args.begin(), args.end());
    start_on(host, name, program);
  }

  // The topology of the file comment, in lockstep with two walkers.
  void start_topology(int episodes) {
    // The server binary itself: `fastdds discovery` is a Python wrapper that
    // would leave its child behind when signalled.
    start_on(0, "discovery", {"/usr/bin/fast-discovery-server", "-i", "0", "-l", "10.77.0.1", "-p", "11811"});
    start_lamas(0, "store", {"lamas-store"}, {});
    start_lamas(0, "referee", {"lamas-referee"},
             {"--mode", "lockstep", "--wait-walkers", "2", "--game", "gg1", "--algorithm", "proposed",
              "--episodes", std::to_string(episodes), "--seed", std::to_string(kSeed), "--quiet",
              "--out", dir_.path() + "/out"});
    start_lamas(1, "walker-h1", {"lamas-walker"}, {"--id", "walker-h1"});
    start_lamas(2, "walker-h2", {"lamas-walker"}, {"--id", "walker-h2"});
    start_lamas(3, "agent-0", {"lamas-agent"}, {"--agent", "0"});
    start_lamas(3, "agent-1", {"lamas-agent"}, {"--agent", "1"});
  }

  // Issue 14: the table split over two store partitions, each on its own
  // host beside the walker that serves it (the locality assignment gives
  // walker w, in id order, partition w mod 2): store-0 and walker-h1 on h1,
  // store-1 and walker-h2 on h2; the referee and the agents on h0, a third
  // walker (partition 0's second) on h3.
  void start_partitioned_topology(int episodes) {
    start_on(0, "discovery", {"/usr/bin/fast-discovery-server", "-i", "0", "-l", "10.77.0.1", "-p", "11811"});
    start_lamas(1, "store-0", {"lamas-store"}, {"--partition", "0/2"});
    start_lamas(2, "store-1", {"lamas-store"}, {"--partition", "1/2"});
    start_lamas(0, "referee", {"lamas-referee"},
                {"--mode", "lockstep", "--stores", "2", "--wait-walkers", "3", "--game", "gg1", "--algorithm",
                 "proposed", "--episodes", std::to_string(episodes), "--seed", std::to_string(kSeed), "--quiet",
                 "--out", dir_.path() + "/out"});
    start_lamas(1, "walker-h1", {"lamas-walker"}, {"--id", "walker-h1"});
    start_lamas(2, "walker-h2", {"lamas-walker"}, {"--id", "walker-h2"});
    start_lamas(3, "walker-h3", {"lamas-walker"}, {"--id", "walker-h3"});
    start_lamas(0, "agent-0", {"lamas-agent"}, {"--agent", "0"});
    start_lamas(0, "agent-1", {"lamas-agent"}, {"--agent", "1"});
  }

  // Starts `lamas monitor` on h0 and, once it has shown episode 3 while the
  // referee still runs, cuts host `host`'s link; false (with the logs in
  // `why`) when that moment never came.
  bool cut_link_after_three_episodes(int host, std::string& why) {
    start_lamas(0, "monitor", {"lamas", "monitor"}, {});
    const auto deadline = std::chrono::steady_clock::now() + 60s;
    while (monitored_episode() < 3 && std::chrono::steady_clock::now() < deadline) {
      std::this_thread::sleep_for(50ms);
    }
    if (monitored_episode() < 3 || !running("referee")) {
      why = "the monitor showed episode " + std::to_string(monitored_episode()) + ", referee " +
            (running("referee") ? "running" : "ended") + "\n" + log("monitor") + log("referee");
      return false;
    }
    hosts_.set_link(host, false);
    return true;
  }

  int wait(const std::string& name, std::chrono::milliseconds timeout) {
    if (group_.running(name) && !group_.wait_for(name, timeout)) return -1;
    return group_.exits().at(name).code;
  }
  bool running(const std::string& name) { return group_.reap(), group_.running(name); }
  std::string log(const std::string& name) const { return lamas::testing::ReadText(dir_.path() + "/" + name + ".log"); }
  std::string summary() const { return lamas::testing::ReadText(dir_.path() + "/out/summary.json"); }

  // The last episode `lamas monitor` (on h0) has shown, -1 before any.
  int monitored_episode() const {
    const std::string text = log("monitor");
    static const std::regex line("episode +([0-9]+) /");
    int last = -1;
    for (auto it = std::sregex_iterator(text.begin(), text.end(), line); it != std::sregex_iterator(); ++it) {
      last = std::stoi((*it)[1]);
    }
    return last;
  }

 private:
  Hosts hosts_;
  lamas::testing::TempDir dir_;
  ProcessGroup group_;
};

std::string InProcessHash(int episodes) {
  return JsonField(TrainSummary(QuickRunFlags(episodes, kSeed)), "table_sha256");
}

TEST(MultiHost, LockstepAcrossFourNetworkNamespacesGivesTheInProcessTable) {
  if (!NetnsAvailable()) GTEST_SKIP() << "needs root and `ip netns`";
  MultiHostRun run;
  ASSERT_TRUE(run.ok()) << run.hosts().error();
  run.start_topology(25);
  ASSERT_EQ(run.wait("referee", 120s), 0) << run.log("referee") << run.log("store") << run.log("discovery");
  const std::string summary = run.summary();
  EXPECT_EQ(JsonField(summary, "table_sha256"), InProcessHash(25));
  EXPECT_EQ(JsonField(summary, "walkers_max"), "2");
  EXPECT_EQ(JsonField(summary, "entropy_only_steps"), "0");
  for (const std::string name : {"store", "walker-h1", "walker-h2", "agent-0", "agent-1"}) {
    EXPECT_EQ(run.wait(name, 10s), 0) << name << ": " << run.log(name);
  }
}

TEST(MultiHost, CuttingOneWalkerHostsLinkMidRunStillCompletesTheRun) {
  if (!NetnsAvailable()) GTEST_SKIP() << "needs root and `ip netns`";
  constexpr int kEpisodes = 60;
  MultiHostRun run;
  ASSERT_TRUE(run.ok()) << run.hosts().error();
  run.start_topology(kEpisodes);
  std::string why;
  ASSERT_TRUE(run.cut_link_after_three_episodes(2, why)) << why;

  ASSERT_EQ(run.wait("referee", 120s), 0) << run.log("referee") << run.log("store");
  // h1's walker took over h2's groups; S7 makes the recomputed steps identical.
  EXPECT_EQ(JsonField(run.summary(), "table_sha256"), InProcessHash(kEpisodes));
  EXPECT_EQ(run.wait("walker-h1", 10s), 0) << run.log("walker-h1");
  EXPECT_TRUE(run.running("walker-h2")) << "cut off, it never sees the end: " << run.log("walker-h2");
}

TEST(MultiHost, TwoStorePartitionHostsWithTheirWalkersAndACutWalkerLinkGiveTheInProcessTable) {
  if (!NetnsAvailable()) GTEST_SKIP() << "needs root and `ip netns`";
  constexpr int kEpisodes = 60;
  MultiHostRun run;
  ASSERT_TRUE(run.ok()) << run.hosts().error();
  run.start_partitioned_topology(kEpisodes);
  std::string why;
  ASSERT_TRUE(run.cut_link_after_three_episodes(3, why)) << why << run.log("store-0") << run.log("store-1");

  ASSERT_EQ(run.wait("referee", 180s), 0) << run.log("referee") << run.log("store-0") << run.log("store-1");
  const std::string summary = run.summary();
  EXPECT_EQ(JsonField(summary, "table_sha256"), InProcessHash(kEpisodes));
  EXPECT_EQ(JsonField(summary, "store_partitions"), "2");
  EXPECT_EQ(JsonField(summary, "walkers_max"), "3");
  EXPECT_EQ(JsonField(summary, "store_rejected"), "0");
  for (const std::string name : {"store-0", "store-1", "walker-h1", "walker-h2", "agent-0", "agent-1"}) {
    EXPECT_EQ(run.wait(name, 10s), 0) << name << ": " << run.log(name);
  }
  EXPECT_TRUE(run.running("walker-h3")) << "cut off, it never sees the end: " << run.log("walker-h3");
}

}  // namespace
}  // namespace lamas::net::testing
