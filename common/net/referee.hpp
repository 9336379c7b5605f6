// File: referee.hpp
// The lamas-referee process: the referee role (common/protocol/machines.hpp,
// RefereeMachine: the episode loop of `lamas train` played over the wire) on
// a DDS participant (role_host.hpp). This file adds what is process-level:
// flags, the store's checkpoint to resume from (--resume-from: a lockstep run
// continues at the store's position, with --stores K partition 0's; one it cannot continue is refused with
// one line and exit code 2, the file left as it is), a fresh run id, the
// progress bar and the outputs (the same as `lamas train --runs 1`, plus the
// DDS figures under "dds").
//
//   RefereeOptions options;  // game, config, seed from the run flags
//   Referee referee(options, stop);
//   RunEnd end = referee.run();  // writes options.out, prints --json
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>

#include "common/algorithms/learner.hpp"
#include "common/protocol/run_spec.hpp"
#include "common/net/metrics_endpoint.hpp"
#include "common/net/service.hpp"

namespace lamas::net {

struct RefereeOptions {
  NodeOptions node;
  MetricsOptions metrics;  // --metrics-port, --metrics-address
  GamePtr game;
  RunConfig config;
  std::uint64_t seed = 1;
  protocol::RunMode mode = protocol::RunMode::kLockstep;
  std::uint64_t run_id = 0;   // 0: FreshRunId()
  int stores = 1;             // store partitions the table is split over (issue 14)
  int wait_walkers = 0;       // walkers that must hold groups before step 0 (0: whoever is there)
  double start_grace_s = 2;   // wait_walkers 0: step 0 waits this long for the walkers present
  double walker_grace_s = 5;  // async: no walker this long, the step goes on entropy-only
  int retick_ms = 500;        // a stalled step is re-announced this often
  int startup_timeout_s = 120;
  std::string out;            // "" = write nothing
  bool json = false;
  bool track_nash = true;
  bool progress = false;
  // The store's checkpoint: when it exists, the run it holds is continued at
  // its position instead of a new run being started (issue 5).
  std::string resume_from;
  double agent_timeout_s = 2.0;   // an agent silent this long is reported missing
  double agent_give_up_s = 120.0; // ... and after this long the run stops (exit code 2)
};

// Flags other than the run flags (services/lamas/run_flags.hpp) and --mode.
void AddRefereeFlags(CLI::App& app, RefereeOptions& options);

class Referee {
 public:
  Referee(RefereeOptions options, StopSource& stop);
  RunEnd run();

 private:
  RefereeOptions options_;
  StopSource& stop_;
};

}  // namespace lamas::net
