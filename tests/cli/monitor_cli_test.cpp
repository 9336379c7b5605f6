// Tests of the real `lamas monitor` on its plain-text output (issue 11): it
// exits 3 with one line when --once finds no run, ends by itself with exit 0
// and the final figures when the run it watches finishes, and names a secure
// run it cannot read. Each test process uses its own DDS domain; the launches
// run in a process group that is stopped on scope exit, also on failure.
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <filesystem>
#include <functional>
#include <thread>

#include "common/net/process_group.hpp"
#include "tests/dds/support.hpp"
#include "tests/support/command_runner.hpp"

namespace lamas {
namespace {

using std::chrono::seconds;
using testing::JsonField;
using testing::ReadText;
using testing::RunCommand;
using testing::TempDir;

const std::string kLamas = LAMAS_BIN;

struct Processes {
  TempDir dir;
  net::ProcessGroup group;
  std::string log(const std::string& name) const { return dir.path() + "/" + name + ".log"; }
  std::string out() const { return dir.path() + "/out"; }
  ~Processes() {
    group.stop_all(std::chrono::seconds(10));
    net::CleanZombieShm();
  }
};

bool WaitUntil(const std::function<bool()>& done, std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (!done()) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));  // polling, not synchronisation
  }
  return true;
}

std::string Domain() { return std::to_string(dds::testing::ProcessDomain()); }

TEST(MonitorCli, OnceExitsThreeWithOneLineWhenNoRunIsFound) {
  const auto r = RunCommand(kLamas + " monitor --domain " + Domain() + " --once --seconds 2");
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_EQ(r.err, "lamas: no run found on domain " + Domain() + "\n");
  EXPECT_NE(r.out.find("run (waiting for a GameSpec)\n"), std::string::npos) << r.out;
}

TEST(MonitorCli, EndsWithFinishedAndTheFinalFiguresWhenTheRunEnds) {
  constexpr int kEpisodes = 300;
  Processes p;
  const std::string flags = " --game gg1 --seed 4 --episodes " + std::to_string(kEpisodes);
  p.group.start("monitor", kLamas, {"monitor", "--domain", Domain()}, p.log("monitor"));
  p.group.start("launch", kLamas,
                {"launch", "--domain", Domain(), "--quiet", "--game", "gg1", "--seed", "4", "--episodes",
                 std::to_string(kEpisodes), "--out", p.out()},
                p.log("launch"));
  ASSERT_TRUE(p.group.wait_for("launch", seconds(240))) << ReadText(p.log("launch"));
  ASSERT_EQ(p.group.exits().at("launch").code, 0) << ReadText(p.log("launch"));
  // The monitor ends by itself once the last episode is in.
  ASSERT_TRUE(p.group.wait_for("monitor", seconds(60))) << ReadText(p.log("monitor"));
  EXPECT_EQ(p.group.exits().at("monitor").code, 0);
  const std::string text = ReadText(p.log("monitor"));
  const std::string last = text.substr(text.rfind("\nrun "));
  EXPECT_NE(last.find("  game gg1  proposed  lockstep  finished\n"), std::string::npos) << last;
  EXPECT_NE(last.find("\nepisode      300 / 300\n"), std::string::npos) << last;
  EXPECT_NE(last.find(" seen by this monitor; finished\n"), std::string::npos) << last;
  for (const char* agent : {"\nreward a1    ", "\nreward a2    "}) {
    const auto at = last.find(agent);
    ASSERT_NE(at, std::string::npos) << agent << " in " << last;
    EXPECT_NE(last.find(", last ", at), std::string::npos) << last;
    EXPECT_NE(last.find(" .. \u2588 ", at), std::string::npos) << "no scale: " << last;
  }
  // The Nash-path status of the final table, as the in-process run judges it.
  const std::string rate = JsonField(RunCommand(kLamas + " train --runs 1 --json" + flags).out, "nash_path_rate");
  EXPECT_NE(last.find(rate == "1" ? "\nNash path    yes: the greedy policy follows a Nash path\n"
                                  : "\nNash path    not yet: the greedy policy misses a Nash path\n"),
            std::string::npos)
      << "in-process nash_path_rate " << rate << ":\n" << last;
}

TEST(MonitorCli, OnceOnARunningRunShowsEveryAgentsRewardWithItsScaleTheNashPathAndTheTimeLeft) {
  Processes p;
  p.group.start("launch", kLamas, {"launch", "--domain", Domain(), "--quiet", "--episodes", "100000", "--out", p.out()},
                p.log("launch"));
  // Learning has begun once the store has checkpointed an episode.
  ASSERT_TRUE(WaitUntil([&] { return std::filesystem::exists(p.out() + "/store.ckpt.episodes") &&
                                     std::filesystem::file_size(p.out() + "/store.ckpt.episodes") > 0; },
                        seconds(120)))
      << ReadText(p.log("launch"));
  const auto r = RunCommand(kLamas + " monitor --domain " + Domain() + " --once");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("  game gg1  proposed  lockstep\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(" / 100000\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\ntime left    "), std::string::npos) << r.out;
  for (const char* agent : {"\nreward a1    ", "\nreward a2    "}) {
    const auto at = r.out.find(agent);
    ASSERT_NE(at, std::string::npos) << agent << " in " << r.out;
    EXPECT_NE(r.out.find(" .. \u2588 ", at), std::string::npos) << "no scale: " << r.out;
  }
  EXPECT_NE(r.out.find("\nNash path    "), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("finished"), std::string::npos) << r.out;
  p.group.signal("launch", SIGINT);
  ASSERT_TRUE(p.group.wait_for("launch", seconds(60)));
  EXPECT_EQ(p.group.exits().at("launch").code, 130) << ReadText(p.log("launch"));
}

TEST(MonitorCli, OnceOnASecureRunWithoutSecuritySaysTheRunIsProbablySecure) {
  Processes p;
  p.group.start("launch", kLamas,
                {"launch", "--domain", Domain(), "--quiet", "--secure", "--episodes", "100000", "--out", p.out()},
                p.log("launch"));
  // The roles are up and learning once the store has checkpointed.
  ASSERT_TRUE(WaitUntil([&] { return std::filesystem::exists(p.out() + "/store.ckpt"); }, seconds(120)))
      << ReadText(p.log("launch"));
  const auto r = RunCommand(kLamas + " monitor --domain " + Domain() + " --once");
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_EQ(r.err, "lamas: participants on domain " + Domain() +
                       " but no GameSpec could be read: the run is probably secure; give --security DIR\n");
  // How many of the run's participants the monitor discovered before it gave
  // up on a GameSpec depends on discovery timing: one or more.
  EXPECT_NE(r.out.find(" seen, but no GameSpec can be read: the run is probably secure; give "
                       "--security DIR)\n"),
            std::string::npos)
      << r.out;
  EXPECT_TRUE(r.out.find("(1 participant seen, ") != std::string::npos ||
              r.out.find(" participants seen, ") != std::string::npos)
      << r.out;
  p.group.signal("launch", SIGINT);
  ASSERT_TRUE(p.group.wait_for("launch", seconds(60)));
  EXPECT_EQ(p.group.exits().at("launch").code, 130) << ReadText(p.log("launch"));
}

}  // namespace
}  // namespace lamas
