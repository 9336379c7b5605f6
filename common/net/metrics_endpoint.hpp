// File: metrics_endpoint.hpp
// The Prometheus endpoint of a lamas service (--metrics-port P, on
// --metrics-address, 127.0.0.1 by default): a registry the service's metrics
// (role_metrics.hpp) live in, served as Prometheus text at
// http://ADDRESS:P/metrics by prometheus-cpp's pull exposer, which runs its own
// thread. It lives at the process edge only, never in common/protocol: the
// machines stay DDS-free and thread-free, and the metrics are read off what
// they already count.
//
//   MetricsEndpoint endpoint(options.metrics);   // UsageError when the port is taken
//   StoreMetrics metrics(endpoint.registry(), store);
#pragma once

#include <CLI/CLI.hpp>
#include <memory>
#include <string>

namespace prometheus {
class Exposer;
class Registry;
}  // namespace prometheus

namespace lamas::net {

struct MetricsOptions {
  int port = 0;                       // 0: no endpoint
  std::string address = "127.0.0.1";  // 0.0.0.0 in a container
};
void AddMetricsFlags(CLI::App& app, MetricsOptions& options);

class MetricsEndpoint {
 public:
  // Serves the registry when options.port > 0; throws UsageError (one line)
  // when ADDRESS:PORT cannot be bound.
  explicit MetricsEndpoint(const MetricsOptions& options);
  ~MetricsEndpoint();
  MetricsEndpoint(const MetricsEndpoint&) = delete;
  MetricsEndpoint& operator=(const MetricsEndpoint&) = delete;

  prometheus::Registry& registry() { return *registry_; }

 private:
  std::shared_ptr<prometheus::Registry> registry_;
  std::unique_ptr<prometheus::Exposer> exposer_;
};

// True when ADDRESS:PORT can be bound now (a TCP listening socket).
bool PortFree(const std::string& address, int port);

}  // namespace lamas::net
