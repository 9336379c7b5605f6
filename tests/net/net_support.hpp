// File: net_support.hpp
// What the multi-process tests of the networked system share: the paths of the
// real executables, this test process's DDS domain (tests/dds/support.hpp, so
// ctest -j runs never talk to each other), `lamas train` / `lamas launch`
// summaries, and a Topology that starts the lamas-* services one by one (their
// logs in a temporary directory) and stops every one of them, by pid, when it
// goes out of scope, also when an assertion fails. Its services are one run,
// named "topology".
//
//   Topology t;
//   t.start_store();
//   t.start_referee({"--mode", "lockstep", "--episodes", "20"});
//   t.start_agents(2);
//   t.start_walker("w0");
//   EXPECT_EQ(t.wait_referee(), 0);
#pragma once

#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include "common/dds/reader.hpp"
#include "common/dds/waitset_loop.hpp"
#include "common/net/net_node.hpp"
#include "common/net/process_group.hpp"
#include "tests/support/command_runner.hpp"

namespace lamas::net::testing {

std::string Bin(const std::string& program);  // an executable of the build
int Domain();                                  // this process's DDS domain id
NodeOptions NodeOn(int domain);                // the default profile on `domain`, every run's partition

// The run flags every quick test shares: GG1, proposed, few episodes.
std::string QuickRunFlags(int episodes, int seed);

// `lamas train --runs 1 --json FLAGS`; fails the test when it does not exit 0.
std::string TrainSummary(const std::string& flags);
// `lamas launch --json --quiet --domain D FLAGS`.
lamas::testing::CommandResult Launch(const std::string& flags);

class Topology {
 public:
  Topology();
  ~Topology();
  Topology(const Topology&) = delete;
  Topology& operator=(const Topology&) = delete;

  void start(const std::string& name, const std::string& program, std::vector<std::string> args);
  void start_store(std::vector<std::string> extra = {});
  // lamas-referee with an --out directory of its own (referee_summary()).
  void start_referee(std::vector<std::string> run_args);
  void start_agents(int n, std::vector<std::string> extra = {});
  void start_walker(const std::string& id, std::vector<std::string> extra = {});

  // Exit code of `name`, or -1 when it has not ended within `timeout`.
  int wait(const std::string& name, std::chrono::milliseconds timeout);
  std::string log(const std::string& name) const;
  std::string referee_summary() const;  // its summary.json; "" before the end
  ProcessGroup& group() { return group_; }
  int domain() const { return domain_; }

 private:
  lamas::testing::TempDir dir_;
  ProcessGroup group_;
  int domain_;
};

// Watches a run from the test process: the referee's EpisodeReports and the
// store's WalkerAssignments (durable, so it may start after the run).
class RunObserver {
 public:
  using Clock = std::chrono::steady_clock;
  explicit RunObserver(int domain);

  // True once an EpisodeReport of episode >= `episode` (0-based) arrived.
  bool await_episode(int episode, std::chrono::milliseconds timeout);
  // When the store first assigned dummy states to `walker`; nullopt on timeout.
  std::optional<Clock::time_point> await_states_for(const std::string& walker,
                                                    std::chrono::milliseconds timeout);

 private:
  void take();

  NetNode node_;
  dds::Reader<wire::EpisodeReport> reports_;
  dds::Reader<wire::WalkerAssignment> assignments_;
  dds::WaitSetLoop loop_;
  long last_episode_ = -1;
  std::vector<std::pair<std::string, Clock::time_point>> assigned_;
};

}  // namespace lamas::net::testing
