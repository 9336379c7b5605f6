// File: process_group.hpp
// The child processes of `lamas launch` and of the multi-process tests: each
// child runs a real executable with stdin from /dev/null and stdout + stderr
// in its own log file, in its own process group (a terminal's Ctrl-C reaches
// only the parent, which forwards it), and gets SIGTERM if the parent dies
// (PR_SET_PDEATHSIG). Children are signalled one by one by pid, never by name.
// The destructor stops and reaps every child still running.
//
//   ProcessGroup group;
//   group.start("walker-0", "/path/lamas-walker", {"--domain", "7"}, "/tmp/w0.log");
//   for (const ChildExit& e : group.reap()) ...;   // non-blocking
//   group.stop_all(std::chrono::seconds(5));        // SIGTERM, then SIGKILL
#pragma once

#include <sys/types.h>

#include <chrono>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace lamas::net {

struct ChildExit {
  std::string name;
  pid_t pid = -1;
  int code = -1;             // exit status, or 128 + signal
  bool signaled = false;
  std::int64_t peak_rss_bytes = 0;  // the largest over the name's incarnations (restarts)
  double cpu_seconds = 0.0;         // user + system, summed over the name's incarnations
};

class ProcessGroup {
 public:
  ProcessGroup() = default;
  ~ProcessGroup();
  ProcessGroup(const ProcessGroup&) = delete;
  ProcessGroup& operator=(const ProcessGroup&) = delete;

  // Throws UsageError when the executable cannot be started or the log opened.
  // `append_log`: a restarted child continues its log instead of truncating it.
  pid_t start(const std::string& name, const std::string& path, const std::vector<std::string>& args,
              const std::string& log_path, bool append_log = false);

  // Children that ended since the last call (non-blocking).
  std::vector<ChildExit> reap();
  // Blocks until `name` ends or `timeout` passes; true when it ended.
  bool wait_for(const std::string& name, std::chrono::milliseconds timeout);
  bool running(const std::string& name) const { return running_.count(name) > 0; }
  std::vector<std::string> running_names() const;
  pid_t pid_of(const std::string& name) const;

  void signal(const std::string& name, int signal) const;
  // SIGTERM to every running child, SIGKILL to those still running after
  // `grace`; reaps them all. True when none had to be killed.
  bool stop_all(std::chrono::milliseconds grace);

  // Every ended child so far, by name.
  const std::map<std::string, ChildExit>& exits() const { return exits_; }

 private:
  std::map<std::string, pid_t> running_;
  std::map<std::string, ChildExit> exits_;
};

// Removes the Fast DDS SHM files of dead processes from /dev/shm
// (dds/zombie_shm.hpp; live participants' files are left alone). Quiet; best effort.
void CleanZombieShm();

// The directory of the running executable (/proc/self/exe).
std::string ExecutableDir();

}  // namespace lamas::net
