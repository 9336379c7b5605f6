// File: launch_command.hpp
// `lamas launch` and `lamas monitor`: the networked system on this machine
// (design.md section 2). LaunchPlan is the one place that says which
// processes a run consists of and the exact command line of each, so that
// deploy/docker-compose.yml can be checked against it:
//   lamas-store    --domain D --checkpoint DIR/store.ckpt [--checkpoint-every-steps N]
//                  [--checkpoint-every-seconds S] [--checkpoint-sync-seconds S]
//                  [--full-checkpoint-every-steps N]
//   lamas-referee  --domain D --mode M <run flags> --out DIR --resume-from DIR/store.ckpt
//                  --quiet [--wait-walkers N]   (step 0: whichever walkers are there, or N)
//   lamas-agent    --domain D --agent i [--max-staleness S]   (one per real agent)
//   lamas-walker   --domain D [--sweeps-per-step R] [--nice N] (W of them; R only when
//                  not 1; N: --walker-nice, by default kAsyncWalkerNice in async, none in lockstep)
// With --stores K > 1 the stores are `--checkpoint DIR/store-P.ckpt --partition P/K`
// and the referee `--stores K --resume-from DIR/store-0.ckpt` (partition 0
// follows the run position).
// plus `--run NAME` on each (the run's DDS partition; a launch refuses a name
// already in use on the domain, exit 2), `--dds-profile FILE` on each when a
// profile is given, and `--security DIR` with --secure (deploy/security/).
// Supervision is compose's `restart: on-failure` (issue 5) with the error kinds
// of common/core/error.hpp (DecideChildFate): a child that dies from a signal
// or exits non-zero - 3, a RuntimeFailure, or 1 - is started again with the
// same command line (at most --max-restarts times each) after --restart-delay
// seconds, the restart logged with its role and pids; exit code 2 (a refusal,
// e.g. a checkpoint of another game) is never retried, since the same
// arguments would be refused again: the launch reports it and exits 2. A child
// still failing after its restarts ends the launch with exit 3.
// Before any process starts the launcher checks its inputs (launch_checks.hpp);
// a run ends with a human summary (launch_summary.hpp); Ctrl-C keeps the work
// and `--resume OUT` continues it (launch_resume.hpp).
//
//   LaunchOptions options;  // --game gg1 --walkers 4 ...
//   for (const ChildCommand& c : LaunchPlan(options, /*num_agents=*/2)) std::cout << c.line() <<
//   "\n";
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>
#include <vector>

#include "common/net/process_group.hpp"
#include "common/protocol/machines.hpp"
#include "services/lamas/run_flags.hpp"

namespace lamas {

// The niceness `lamas launch` gives async walkers: their work is off the
// step's critical path, and on shared cores the store, referee and agents
// then run first. Measured on 2 cores (21 Dec 2026, docs/engine-speed.md): the
// 16x16 grid's 6 async episodes 52.6 -> 36.1 s with all dummy work applied,
// GG1 at --max-staleness 0 926-951 -> 1,046-1,053 steps/s; lockstep walkers
// are on the critical path (1,174-1,183 -> 1,014-1,082 steps/s niced), so 0.
inline constexpr int kAsyncWalkerNice = 10;

struct LaunchOptions {
  RunFlags run;
  std::string mode = "lockstep";
  int walkers = 2;
  int stores = 1;            // store partitions (lamas-store --partition i/K each)
  int wait_walkers = 0;      // the referee's --wait-walkers (0: whoever is there after its start grace)
  double start_grace_s = -1; // the referee's --start-grace (-1: its default, 2 s)
  double walker_pace = protocol::kWalkerPace;  // async: walkers' --sweeps-per-step (0: no cap)
  int walker_nice = -1;      // walkers' --nice (-1: kAsyncWalkerNice in async, 0 in lockstep)
  int domain = 0;
  std::string run_name;  // --run: the run's name on the domain ("" = a fresh one)
  std::string profile;  // "" = the services' default (loopback)
  bool secure = false;   // --secure [DIR]: every child gets --security DIR
  std::string security;  // "" with secure: fresh keys in OUT/security
  std::string out;      // the referee's --out; launch logs go to OUT/logs
  bool json = false;
  bool quiet = false;
  bool dry_run = false;
  int max_restarts = 3;                   // per child
  double restart_delay_s = 1.5;           // > the 1 s DDS participant lease (deploy/profiles)
  std::int64_t checkpoint_every_steps = -1;   // -1: the store's default
  double checkpoint_every_seconds = -1;
  double checkpoint_sync_seconds = -1;  // -1: the store's default
  std::int64_t full_checkpoint_every_steps = -1;  // -1: the store's default
  int max_staleness = -1;               // -1: the agents' default
  int max_walker_lag = protocol::kMaxWalkerLag;  // async: the store's --max-walker-lag (-1: off)
  int metrics_port = 0;                 // 0: none; else the store's, the others after (launch_metrics.hpp)
  std::string metrics_address;          // "" = the services' default (127.0.0.1)
  std::string resume;                   // --resume DIR (launch_resume.hpp)
  bool resuming = false;                // the options were read back from DIR/launch.args
  std::vector<std::string> given_args;  // the flags as given, kept in OUT/launch.args
};

struct ChildCommand {
  std::string name;     // store, referee, agent-0, walker-0, ...
  std::string program;  // an executable name, found next to `lamas`
  std::vector<std::string> args;

  std::string line() const;  // program and args, space-separated
};

std::vector<ChildCommand> LaunchPlan(const LaunchOptions& options, int num_agents);

enum class ChildFate {
  kDone,     // exited 0
  kRestart,  // a runtime failure or a signal, restarts left
  kRefused,  // exited 2: its configuration was refused
  kFailed,   // a runtime failure with no restart left
};
ChildFate DecideChildFate(const net::ChildExit& exit, int restarts_so_far, int max_restarts);

// The store's checkpoint in a launch's output directory.
// The checkpoint file of store partition `partition` of `partitions` in `out`
// (store.ckpt for the single store, store-P.ckpt for partition P).
std::string LaunchCheckpointPath(const std::string& out, int partition = 0, int partitions = 1);

void AddLaunchCommand(CLI::App& app);
void AddMonitorCommand(CLI::App& app);

}  // namespace lamas
