// File: run_directory.hpp
// The lamas runs on a DDS domain (design section 2: every run has a name, and
// runs that share a domain never see each other's samples). A process of run
// NAME puts its endpoints in the DDS partition RunPartition(NAME) and says
// RunUserData(NAME) in its participant discovery data; RunDirectory listens to
// participant discovery and tells which runs are there:
//   launch     refuses a name in use (RefuseRunInUse: exit 2, never a hang)
//   store, agents, walkers without --run   join the only run present (JoinOnlyRun)
//
//   std::string name = options.node.run.empty() ? JoinOnlyRun(options.node, stop, "lamas-walker") : options.node.run;
#pragma once

#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "common/net/service.hpp"

namespace lamas::net {

std::string RunPartition(const std::string& run);  // "lamas.NAME"
std::string RunUserData(const std::string& run);   // "lamas-run=NAME"
// "run-" and 8 random hex digits.
std::string FreshRunName();
// Throws UsageError unless `run` is 1..64 letters, digits, '-', '_' or '.'.
void CheckRunName(const std::string& run);

class RunDirectory {
 public:
  explicit RunDirectory(const NodeOptions& options);
  ~RunDirectory();
  RunDirectory(const RunDirectory&) = delete;
  RunDirectory& operator=(const RunDirectory&) = delete;

  // The runs with a live participant, sorted.
  std::vector<std::string> runs() const;
  // Waits until the set of runs changes or `timeout` passes; false when stopped.
  bool wait_change(std::chrono::milliseconds timeout, const StopSource& stop);

 private:
  class Listener;
  std::unique_ptr<Listener> listener_;
  std::unique_ptr<struct RunDirectoryParticipant> participant_;
};

// How long a launch looks for a run of its name before it starts (discovery
// on loopback answers in well under this).
inline constexpr std::chrono::milliseconds kRunProbe{1500};

// Throws UsageError("run NAME is already in use on domain D ...") when a
// participant of run `options.run` shows up within kRunProbe.
void RefuseRunInUse(const NodeOptions& options);

// The only run on the domain ("" when stopped): waits for one, then `settle` more; throws
// UsageError when several are there. Logs with `who` while it waits.
std::string JoinOnlyRun(const NodeOptions& options, const StopSource& stop, const std::string& who,
                        std::chrono::milliseconds settle = std::chrono::milliseconds(1000));

}  // namespace lamas::net
