// File: launch_metrics.hpp
// `lamas launch --metrics-port P [--metrics-address A]`: every child serves
// Prometheus metrics (common/net/metrics_endpoint.hpp) on its own port, in
// the plan's order: the store P, the referee P+1, the agents and then the
// walkers the ports after. --dry-run shows them in the command lines.
//
//   AssignMetricsPorts(plan, 9464, "");   // appends --metrics-port to each child
//   RefuseBusyMetricsPorts(plan, 9464, "");  // before any child starts: UsageError
#pragma once

#include <string>
#include <vector>

#include "services/lamas/launch_command.hpp"

namespace lamas {

// Appends "--metrics-port P+i" (and "--metrics-address A" when A is not
// empty) to the i-th child; throws UsageError when the ports pass 65535.
void AssignMetricsPorts(std::vector<ChildCommand>& plan, int first_port, const std::string& address);

// Throws UsageError (one line) naming the first child whose port cannot be bound.
void RefuseBusyMetricsPorts(const std::vector<ChildCommand>& plan, int first_port, const std::string& address);

}  // namespace lamas
