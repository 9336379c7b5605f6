#include "common/net/service.hpp"

#include <algorithm>
#include <iostream>

#include "common/core/error.hpp"
#include "common/dds/participant.hpp"
#include "common/dds/signal_stop.hpp"

namespace lamas::net {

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
    std::cerr << name << ": " << e.what() << "\n";
    return kUsageExitCode;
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
}

}  // namespace lamas::net
