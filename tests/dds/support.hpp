// File: support.hpp
// What the DDS tests and lamas-dds-bench share: a domain id per process (so
// helpers running tests at the same time never talk to each other), a child
// process with a stdout pipe (multi-process tests, the benchmark's peer), and
// /proc inspection of this process's UDP sockets and /dev/shm mappings.
//
//   const int domain = lamas::dds::testing::ProcessDomain();
//   lamas::dds::testing::ChildProcess peer(kPeerPath, {"--role", "pong"});
//   std::string line = peer.read_line(std::chrono::seconds(10));
#pragma once

#include <sys/types.h>

#include <chrono>
#include <set>
#include <string>
#include <vector>

namespace lamas::dds::testing {

// LAMAS_TEST_DOMAIN if set, else the first domain from 10 + pid % 200 on
// (wrapping within 10..209) whose participant-0 port is free on 127.0.0.1;
// fixed for the life of the process.
int ProcessDomain();

// A UDP port on 127.0.0.1 that was free a moment ago (the kernel's choice).
int FreeUdpPort();

class ChildProcess {
 public:
  // Starts `path` with `args` and this process's environment changed by
  // `env`: "NAME=value" sets, "NAME" removes. Its stdout is readable with
  // read_line().
  ChildProcess(const std::string& path, const std::vector<std::string>& args,
               const std::vector<std::string>& env = {});
  // Ends a child still running: SIGTERM, then SIGKILL after 10 s.
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  pid_t pid() const { return pid_; }
  // The next line of the child's stdout without the newline; "" on EOF or
  // after `timeout`.
  std::string read_line(std::chrono::milliseconds timeout);
  void signal(int signal) const;
  // Waits for the child; returns its exit code, or 128 + signal if killed.
  int wait();

 private:
  pid_t pid_ = -1;
  int stdout_fd_ = -1;
  std::string buffer_;
};

// /dev/shm files this process has mapped (Fast DDS segments and ports): every
// SHM file a participant here created or opened ...
std::set<std::string> MappedShmFiles();
// ... with the companions Fast DDS creates next to each (never mapped): the
// "_el"/"_sl" lock files and the port's "sem.<name>_mutex" semaphore.
std::set<std::string> WithCompanionFiles(const std::set<std::string>& files);
// The subset of `files` that exists now.
std::set<std::string> ExistingFiles(const std::set<std::string>& files);

struct UdpSocket {
  std::string local_address;  // dotted IPv4, e.g. "127.0.0.1"
  int local_port = 0;
};

// The IPv4 UDP sockets this process holds (its fds matched by inode against
// /proc/net/udp).
std::vector<UdpSocket> OwnUdpSockets();

}  // namespace lamas::dds::testing
