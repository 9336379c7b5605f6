// File: sim_support.hpp
// Shared set-up of the simulator's tests: a small GG1 run (the proposed
// algorithm, maximum dummies) and a search for the first failing schedule.
#pragma once

#include <cstdint>
#include <optional>

#include "common/games/registry.hpp"
#include "common/sim/simulation.hpp"

namespace lamas::sim::testing {

inline SimConfig SmallRun(protocol::RunMode mode, FaultOptions faults, int episodes = 20, int walkers = 3) {
  SimConfig config;
  config.game = LoadGame("gg1");
  config.config.algorithm = "proposed";
  config.config.episodes = episodes;
  config.config.a = 0.05;
  config.config.K = 1.0;
  config.config.dummy_states = -1;
  config.mode = mode;
  config.walkers = walkers;
  config.faults = faults;
  return config;
}

// The first schedule in seeds [first, first + count) that fails, with the
// run's seed fixed (one reference for all).
inline std::optional<ScheduleResult> FirstFailure(const SimConfig& config, std::uint64_t first, int count) {
  const Reference reference = RunReference(config);
  for (int i = 0; i < count; ++i) {
    ScheduleResult r = RunSchedule(config, reference, first + static_cast<std::uint64_t>(i));
    if (!r.passed) return r;
  }
  return std::nullopt;
}

}  // namespace lamas::sim::testing
