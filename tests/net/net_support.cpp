#include "tests/net/net_support.hpp"

#include <gtest/gtest.h>

#include "common/net/process_group.hpp"
#include "tests/dds/support.hpp"

namespace lamas::protocol {}
namespace lamas::net::testing {
using namespace lamas::protocol;  // NOLINT: the roles are built on the protocol core

std::string Bin(const std::string& program) { return std::string(LAMAS_BIN_DIR) + "/" + program; }

int Domain() { return lamas::dds::testing::ProcessDomain(); }

NodeOptions NodeOn(int domain) {
  NodeOptions options;
  options.domain = domain;
  return options;
}

std::string QuickRunFlags(int episodes, int seed) {
  return "--game gg1 --algorithm proposed --episodes " + std::to_string(episodes) + " --seed " +
         std::to_string(seed);
}

std::string TrainSummary(const std::string& flags) {
  const auto r = lamas::testing::RunCommand(Bin("lamas") + " train --runs 1 --json " + flags);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return r.out;
}

lamas::testing::CommandResult Launch(const std::string& flags) {
  return lamas::testing::RunCommand(Bin("lamas") + " launch --json --quiet --domain " +
                                    std::to_string(Domain()) + " " + flags);
}

Topology::Topology() : domain_(Domain()) {}

Topology::~Topology() {
  group_.stop_all(std::chrono::milliseconds(3000));
  CleanZombieShm();
}

void Topology::start(const std::string& name, const std::string& program, std::vector<std::string> args) {
  // One named run (its DDS partition); the tests' own participants (NodeOn:
  // every run's partition) reach it.
  args.insert(args.begin(), {"--domain", std::to_string(domain_), "--run", "topology"});
  group_.start(name, Bin(program), args, dir_.path() + "/" + name + ".log");
}

void Topology::start_store(std::vector<std::string> extra) { start("store", "lamas-store", std::move(extra)); }

void Topology::start_referee(std::vector<std::string> run_args) {
  run_args.insert(run_args.end(), {"--quiet", "--out", dir_.path() + "/referee-out"});
  start("referee", "lamas-referee", std::move(run_args));
}

void Topology::start_agents(int n, std::vector<std::string> extra) {
  for (int i = 0; i < n; ++i) {
    std::vector<std::string> args = {"--agent", std::to_string(i)};
    args.insert(args.end(), extra.begin(), extra.end());
    start("agent-" + std::to_string(i), "lamas-agent", std::move(args));
  }
}

void Topology::start_walker(const std::string& id, std::vector<std::string> extra) {
  extra.insert(extra.begin(), {"--id", id});
  start(id, "lamas-walker", std::move(extra));
}

int Topology::wait(const std::string& name, std::chrono::milliseconds timeout) {
  if (group_.running(name) && !group_.wait_for(name, timeout)) return -1;
  const auto it = group_.exits().find(name);
  return it == group_.exits().end() ? -1 : it->second.code;
}

std::string Topology::log(const std::string& name) const {
  return lamas::testing::ReadText(dir_.path() + "/" + name + ".log");
}

std::string Topology::referee_summary() const {
  return lamas::testing::ReadText(dir_.path() + "/referee-out/summary.json");
}

RunObserver::RunObserver(int domain)
    : node_(NodeOn(domain)), reports_(node_.episode_report), assignments_(node_.assignment) {
  loop_.attach(reports_);
  loop_.attach(assignments_);
}

void RunObserver::take() {
  for (const wire::EpisodeReport& r : reports_.take()) {
    last_episode_ = std::max(last_episode_, static_cast<long>(r.episode()));
  }
  for (const wire::WalkerAssignment& a : assignments_.take()) {
    if (!a.dummy_states().empty()) assigned_.emplace_back(a.walker().to_string(), Clock::now());
  }
}

bool RunObserver::await_episode(int episode, std::chrono::milliseconds timeout) {
  const Clock::time_point deadline = Clock::now() + timeout;
  for (take(); last_episode_ < episode; take()) {
    if (Clock::now() >= deadline) return false;
    loop_.wait(std::chrono::milliseconds(20));
  }
  return true;
}

std::optional<RunObserver::Clock::time_point> RunObserver::await_states_for(
    const std::string& walker, std::chrono::milliseconds timeout) {
  const Clock::time_point deadline = Clock::now() + timeout;
  for (;;) {
    take();
    for (const auto& [name, when] : assigned_) {
      if (name == walker) return when;
    }
    if (Clock::now() >= deadline) return std::nullopt;
    loop_.wait(std::chrono::milliseconds(20));
  }
}

}  // namespace lamas::net::testing
