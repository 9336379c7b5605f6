#include "common/net/process_group.hpp"

#include <algorithm>

#include "common/dds/zombie_shm.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <thread>

#include "common/core/error.hpp"

namespace lamas::protocol {}
namespace lamas::net {
using namespace lamas::protocol;  // NOLINT: the roles are built on the protocol core
namespace {

ChildExit Decode(const std::string& name, pid_t pid, int status, const rusage& usage) {
  ChildExit out;
  out.name = name;
  out.pid = pid;
  out.signaled = WIFSIGNALED(status);
  out.code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  out.peak_rss_bytes = static_cast<std::int64_t>(usage.ru_maxrss) * 1024;
  const auto seconds = [](const timeval& t) { return static_cast<double>(t.tv_sec) + 1e-6 * t.tv_usec; };
  out.cpu_seconds = seconds(usage.ru_utime) + seconds(usage.ru_stime);
  return out;
}

}  // namespace

ProcessGroup::~ProcessGroup() { stop_all(std::chrono::seconds(5)); }

pid_t ProcessGroup::start(const std::string& name, const std::string& path,
                          const std::vector<std::string>& args, const std::string& log_path,
                          bool append_log) {
  LAMAS_CHECK(!running(name), "child names are unique");
  if (::access(path.c_str(), X_OK) != 0) throw UsageError("cannot run " + path + " (not found or not executable)");
  const int log = ::open(log_path.c_str(), O_WRONLY | O_CREAT | O_CLOEXEC | (append_log ? O_APPEND : O_TRUNC), 0644);
  if (log < 0) throw UsageError("cannot open log file " + log_path);
  const int null = ::open("/dev/null", O_RDONLY | O_CLOEXEC);
  std::vector<char*> argv;
  argv.push_back(const_cast<char*>(path.c_str()));
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid == 0) {
    // Only async-signal-safe calls between fork and exec.
    ::setpgid(0, 0);
    ::prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (::getppid() != parent) ::_exit(127);
    sigset_t none;
    sigemptyset(&none);
    ::sigprocmask(SIG_SETMASK, &none, nullptr);
    ::dup2(null, STDIN_FILENO);
    ::dup2(log, STDOUT_FILENO);
    ::dup2(log, STDERR_FILENO);
    ::execv(path.c_str(), argv.data());
    ::_exit(127);
  }
  ::close(log);
  ::close(null);
  if (pid < 0) throw UsageError("cannot fork to start " + path);
  running_[name] = pid;
  return pid;
}

std::vector<ChildExit> ProcessGroup::reap() {
  std::vector<ChildExit> ended;
  for (auto it = running_.begin(); it != running_.end();) {
    int status = 0;
    rusage usage{};
    if (::wait4(it->second, &status, WNOHANG, &usage) == it->second) {
      ended.push_back(Decode(it->first, it->second, status, usage));
      ChildExit& kept = exits_[it->first];
      const ChildExit earlier = kept;
      kept = ended.back();
      kept.cpu_seconds += earlier.cpu_seconds;
      kept.peak_rss_bytes = std::max(kept.peak_rss_bytes, earlier.peak_rss_bytes);
      it = running_.erase(it);
    } else {
      ++it;
    }
  }
  return ended;
}

bool ProcessGroup::wait_for(const std::string& name, std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    reap();
    if (!running(name)) return true;
    if (std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

std::vector<std::string> ProcessGroup::running_names() const {
  std::vector<std::string> names;
  for (const auto& [name, pid] : running_) names.push_back(name);
  return names;
}

pid_t ProcessGroup::pid_of(const std::string& name) const {
  const auto it = running_.find(name);
  if (it != running_.end()) return it->second;
  const auto done = exits_.find(name);
  return done != exits_.end() ? done->second.pid : -1;
}

void ProcessGroup::signal(const std::string& name, int signal) const {
  const auto it = running_.find(name);
  if (it != running_.end()) ::kill(it->second, signal);
}

bool ProcessGroup::stop_all(std::chrono::milliseconds grace) {
  reap();
  for (const auto& [name, pid] : running_) ::kill(pid, SIGTERM);
  const auto deadline = std::chrono::steady_clock::now() + grace;
  while (!running_.empty() && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    reap();
  }
  const bool clean = running_.empty();
  for (const auto& [name, pid] : running_) ::kill(pid, SIGKILL);
  while (!running_.empty()) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    reap();
  }
  return clean;
}

void CleanZombieShm() { dds::RemoveZombieShmFiles("/dev/shm"); }

std::string ExecutableDir() {
  std::error_code error;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", error);
  return error ? std::string(".") : exe.parent_path().string();
}

}  // namespace lamas::net
