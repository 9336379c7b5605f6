#include "services/lamas/launch_metrics.hpp"

#include "common/core/error.hpp"
#include "common/net/metrics_endpoint.hpp"

namespace lamas {

void AssignMetricsPorts(std::vector<ChildCommand>& plan, int first_port, const std::string& address) {
  const long last = static_cast<long>(first_port) + static_cast<long>(plan.size()) - 1;
  if (last > 65535) {
    throw UsageError("--metrics-port " + std::to_string(first_port) + ": " + std::to_string(plan.size()) +
                     " processes need ports up to " + std::to_string(last) + ", past 65535");
  }
  int port = first_port;
  for (ChildCommand& c : plan) {
    c.args.insert(c.args.end(), {"--metrics-port", std::to_string(port++)});
    if (!address.empty()) c.args.insert(c.args.end(), {"--metrics-address", address});
  }
}

void RefuseBusyMetricsPorts(const std::vector<ChildCommand>& plan, int first_port, const std::string& address) {
  const std::string host = address.empty() ? net::MetricsOptions{}.address : address;
  int port = first_port;
  for (const ChildCommand& c : plan) {
    if (!net::PortFree(host, port)) {
      throw UsageError("--metrics-port " + std::to_string(first_port) + ": port " + std::to_string(port) +
                       " (the " + c.name + "'s) is in use on " + host);
    }
    ++port;
  }
}

}  // namespace lamas
