#include "common/net/service.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "common/algorithms/run_config.hpp"
#include "common/core/error.hpp"
#include "common/dds/participant.hpp"
#include "common/dds/signal_stop.hpp"

namespace lamas::protocol {}
namespace lamas::net {
using namespace lamas::protocol;  // NOLINT: the roles are built on the protocol core

void StopSource::request() {
  requested_.store(true);
  std::lock_guard<std::mutex> lock(mutex_);
  for (dds::WaitSetLoop* loop : loops_) loop->stop();
}

void StopSource::attach(dds::WaitSetLoop& loop) {
  std::lock_guard<std::mutex> lock(mutex_);
  loops_.push_back(&loop);
  if (requested_.load()) loop.stop();
}

void StopSource::detach(dds::WaitSetLoop& loop) {
  std::lock_guard<std::mutex> lock(mutex_);
  loops_.erase(std::remove(loops_.begin(), loops_.end(), &loop), loops_.end());
}

int ServiceMain(const std::string& name, CLI::App& app, int argc, char** argv,
                const std::function<RunEnd(StopSource&)>& body) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << name << ": " << e.what() << " (see " << name << " --help)\n";
    return kUsageExitCode;
  }
  StopSource stop;
  dds::SignalStop signals([&stop] { stop.request(); });
  try {
    if (body(stop) == RunEnd::kFinished) return 0;
    return 128 + (signals.received() != 0 ? signals.received() : SIGTERM);
  } catch (const UsageError& e) {
    std::cerr << name << ": " << FlagMessage(e) << "\n";
    return kUsageExitCode;
  } catch (const RuntimeFailure& e) {
    std::cerr << name << ": " << e.what() << "\n";
    return kRuntimeFailureExitCode;
  } catch (const std::exception& e) {
    std::cerr << name << ": internal error: " << e.what() << "\n";
    return 1;
  }
}

void AddNodeFlags(CLI::App& app, NodeOptions& options) {
  app.add_option("--domain", options.domain, "DDS domain id")
      ->capture_default_str()
      ->check(CLI::Range(0, dds::kMaxDomainId));
  app.add_option("--dds-profile", options.profile,
                 "Fast DDS XML profile, FILE or NAME@FILE (default: $LAMAS_DDS_PROFILE, then loopback.xml)");
  app.add_option("--security", options.security,
                 "DDS Security (PKI-DH, access control, AES-GCM) with the keys in DIR (scripts/make_certs.sh DIR)")
      ->type_name("DIR")
      ->check(CLI::ExistingDirectory);
  std::vector<std::string> roles(std::begin(dds::kSecurityRoles), std::end(dds::kSecurityRoles));
  app.add_option("--security-role", options.security_role,
                 "whose certificate and permissions to use (default: " + DefaultSecurityRole() + ")")
      ->check(CLI::IsMember(roles));
  app.add_option("--run", options.run,
                 "the run's name, its DDS partition (default: the only run on the domain; the referee: a fresh name)")
      ->type_name("NAME");
}

std::string DefaultSecurityRole() {
  std::error_code error;
  const std::string exe = std::filesystem::read_symlink("/proc/self/exe", error).filename().string();
  const std::string prefix = "lamas-";
  if (exe.rfind(prefix, 0) == 0) {
    const std::string role = exe.substr(prefix.size());
    for (std::string_view known : dds::kSecurityRoles) {
      if (role == known) return role;
    }
  }
  return "monitor";
}

void MakeSecurityDir(const std::string& dir) {
  const std::string command = "'" + dds::MakeCertsScript() + "' '" + dir + "' >/dev/null";
  if (std::system(command.c_str()) != 0) throw UsageError("could not create DDS security keys in " + dir);
}

dds::SecurityFiles SecurityFor(const NodeOptions& options) {
  if (options.security.empty()) return {};
  return {options.security, options.security_role.empty() ? DefaultSecurityRole() : options.security_role};
}

}  // namespace lamas::net
