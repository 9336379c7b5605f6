#include "common/net/metrics_endpoint.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <prometheus/exposer.h>
#include <prometheus/registry.h>

#include "common/core/error.hpp"

namespace lamas::net {

void AddMetricsFlags(CLI::App& app, MetricsOptions& options) {
  app.add_option("--metrics-port", options.port, "serve Prometheus text metrics on this TCP port (0: none)")
      ->capture_default_str()
      ->check(CLI::Range(0, 65535));
  app.add_option("--metrics-address", options.address,
                 "the address the metrics port is bound to (0.0.0.0 in a container)")
      ->capture_default_str();
}

bool PortFree(const std::string& address, int port) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  if (fd < 0) return false;
  const int on = 1;
  ::setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &on, sizeof on);  // as civetweb does
  sockaddr_in where{};
  where.sin_family = AF_INET;
  where.sin_port = htons(static_cast<std::uint16_t>(port));
  const bool parsed = ::inet_pton(AF_INET, address.c_str(), &where.sin_addr) == 1;
  const bool free = parsed && ::bind(fd, reinterpret_cast<const sockaddr*>(&where), sizeof where) == 0;
  ::close(fd);
  return free;
}

MetricsEndpoint::MetricsEndpoint(const MetricsOptions& options)
    : registry_(std::make_shared<prometheus::Registry>()) {
  if (options.port <= 0) return;
  const std::string where = options.address + ":" + std::to_string(options.port);
  if (!PortFree(options.address, options.port)) {
    throw UsageError("--metrics-port " + std::to_string(options.port) + ": cannot listen on " + where +
                     " (in use, or not an address of this host)");
  }
  try {
    exposer_ = std::make_unique<prometheus::Exposer>(where, 1);
  } catch (const std::exception& e) {
    throw UsageError("--metrics-port " + std::to_string(options.port) + ": cannot listen on " + where + ": " +
                     e.what());
  }
  exposer_->RegisterCollectable(registry_);
}

MetricsEndpoint::~MetricsEndpoint() = default;

}  // namespace lamas::net
