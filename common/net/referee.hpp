// File: referee.hpp
// The referee process (design section 2): owns the game and the run. It
// publishes GameSpec (durable) and then plays the episodes exactly like
// LaLearner::run_episode: the episode's start state is drawn on the global
// step counter, a step is a Tick to everyone, the real agents' actions back,
// the transition sampled with u(step, kTransition, actor 0), an episode ends on
// a terminal state or after max_steps, and K grows after each episode (every
// process derives K from Tick.episode, see KSchedule).
//   lockstep  step t + 1 is played only on the whole table at version t + 1,
//             i.e. after every update of step t; its Tick goes out with
//             Transition(t), ahead of that table (agents and walkers hold it
//             until the table arrives), except after an episode's last step,
//             whose table the episode is judged on
//   async     steps follow one another as soon as the actions are in
// Restarted with --resume-from (the store's checkpoint), a lockstep referee
// continues that run at the checkpoint's position: same run id, same episode
// and state, the finished episodes' metrics from the checkpoint; anything it
// cannot resume (an async run, another game or seed, an unreadable file)
// stops it with one line and exit code 2, the checkpoint left as it is.
// A real agent that stops answering is reported by name after
// agent_timeout_s and waited for; the step goes on when it is back.
// At the end it builds the same TrainReport as `lamas train --runs 1` from the
// store's final table and writes the same outputs, plus DDS figures under "dds".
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
#include "common/net/service.hpp"

namespace lamas::protocol {}
namespace lamas::net {
using namespace lamas::protocol;  // NOLINT: the roles are built on the protocol core

struct RefereeOptions {
  NodeOptions node;
  GamePtr game;
  RunConfig config;
  std::uint64_t seed = 1;
  RunMode mode = RunMode::kLockstep;
  std::uint64_t run_id = 0;   // 0: FreshRunId()
  int wait_walkers = 0;       // walkers that must hold groups before step 0
  double walker_grace_s = 5;  // no walker this long: the step goes on entropy-only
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
