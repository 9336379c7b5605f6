// File: service.hpp
// What every lamas service main shares (services/*/main.cpp): parse the CLI11
// flags, stop cleanly on SIGINT/SIGTERM (SignalStop, created before any DDS
// entity), and map the outcome to the exit code:
//   0  the run finished          2  a UsageError, a refusal (one line: "lamas-walker: ...";
//   1  an internal error            a ParameterError names its flag)
//   3  a RuntimeFailure          128 + signal  stopped by SIGINT/SIGTERM
//
//   int main(int argc, char** argv) {
//     CLI::App app{"lamas-walker: ..."};
//     lamas::net::WalkerOptions options;
//     lamas::net::AddWalkerFlags(app, options);
//     return lamas::net::ServiceMain("lamas-walker", app, argc, argv,
//         [&](lamas::net::StopSource& stop) { return lamas::net::DummyWalker(options, stop).run(); });
//   }
#pragma once

#include <CLI/CLI.hpp>
#include <atomic>
#include <functional>
#include <mutex>
#include <string>
#include <vector>

#include "common/dds/profile.hpp"
#include "common/dds/waitset_loop.hpp"

namespace lamas::net {

// A stop request shared by a process's loops; thread-safe.
class StopSource {
 public:
  void request();
  bool requested() const { return requested_.load(); }
  // An attached loop is stopped by request() (at once if already requested).
  void attach(dds::WaitSetLoop& loop);
  void detach(dds::WaitSetLoop& loop);

 private:
  std::atomic<bool> requested_{false};
  std::mutex mutex_;
  std::vector<dds::WaitSetLoop*> loops_;
};

// Attaches `loop` to `stop` for the scope of this object.
class StopScope {
 public:
  StopScope(StopSource& stop, dds::WaitSetLoop& loop) : stop_(stop), loop_(loop) { stop_.attach(loop_); }
  ~StopScope() { stop_.detach(loop_); }
  StopScope(const StopScope&) = delete;
  StopScope& operator=(const StopScope&) = delete;

 private:
  StopSource& stop_;
  dds::WaitSetLoop& loop_;
};

enum class RunEnd { kFinished, kStopped };

int ServiceMain(const std::string& name, CLI::App& app, int argc, char** argv,
                const std::function<RunEnd(StopSource&)>& body);

// The flags every service takes: --domain, --dds-profile, and for the secure
// profile (deploy/security/) --security DIR [--security-role ROLE].
struct NodeOptions {
  int domain = 0;
  std::string profile;        // "" = the default (common/dds/profile.hpp)
  std::string security;       // "" = no DDS Security; else a scripts/make_certs.sh directory
  std::string security_role;  // "" = DefaultSecurityRole()
  // The run's name: its DDS partition (run_directory.hpp). "" = the only run
  // on the domain (the referee: a fresh name); a monitor sees every run.
  std::string run;
};
void AddNodeFlags(CLI::App& app, NodeOptions& options);

// The role this executable plays in the secure profile: lamas-<role> gives
// <role> (referee, store, agent, walker); anything else (the `lamas` CLI, tools)
// is a monitor.
std::string DefaultSecurityRole();

// Creates fresh keys for every role in `dir` (must be empty or absent) with
// scripts/make_certs.sh; throws UsageError when the script fails.
void MakeSecurityDir(const std::string& dir);

// The security files `options` select (empty dir: none).
dds::SecurityFiles SecurityFor(const NodeOptions& options);

}  // namespace lamas::net
