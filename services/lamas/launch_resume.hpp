// File: launch_resume.hpp
// Ctrl-C keeps the work of `lamas launch` (issue 11): the launch's own flags are
// kept in OUT/launch.args when it starts; on SIGINT or SIGTERM, once every role
// has stopped, the store's checkpoint stays in OUT and the outputs so far are
// written from it (episodes.csv of the finished episodes, policy.txt/.tsv of the
// table at the checkpointed step, summary.json with "interrupted": true), and
// the command that resumes is printed:
//   lamas launch --resume OUT
// reads OUT/launch.args back, and the store and the referee continue at the
// checkpoint's step (lockstep; an async run cannot be resumed, protocol.md).
//
//   SaveLaunchArgs(out, GivenLaunchArgs(*launch_subcommand));
//   std::cerr << KeepInterruptedWork(out, /*stores=*/1, request, mode, signal, seconds);
//   LaunchOptions again = ...parse(LoadLaunchArgs(out));
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>
#include <vector>

#include "common/experiments/train_runner.hpp"
#include "common/protocol/run_spec.hpp"

namespace lamas {

// The flags given to `sub` on its command line, in the form they would be
// given again, without those that name this launch's outputs (--out, --resume)
// or only print (--dry-run, --help).
std::vector<std::string> GivenLaunchArgs(const CLI::App& sub);

std::string LaunchArgsPath(const std::string& out);  // OUT/launch.args
void SaveLaunchArgs(const std::string& out, const std::vector<std::string>& args);
// Throws UsageError (--resume) when OUT holds no launch to resume.
std::vector<std::string> LoadLaunchArgs(const std::string& out);

// Throws UsageError (--resume) when the store's checkpoint in OUT (partition
// 0's of `stores`) holds every one of the run's `episodes`: the run there has
// finished, nothing is left to resume (and its outputs are not to be overwritten).
void RefuseFinishedRun(const std::string& out, int stores, std::int64_t episodes);

// "<dir of lamas>/lamas launch --resume OUT".
std::string ResumeCommand(const std::string& out);

// Writes the interrupted run's outputs into `out` from the store's checkpoint
// there and returns what to tell the user (lines ending in "\n"): what was
// kept, and the command that resumes. Never throws for a missing checkpoint
// (nothing had been checkpointed yet: it says so). Over `stores` partitions
// the episodes are partition 0's and the table is each partition's own part
// of its checkpoint. `wall_seconds`: how long the launch ran.
std::string KeepInterruptedWork(const std::string& out, int stores, const TrainRequest& request,
                                protocol::RunMode mode, int signal, double wall_seconds);

}  // namespace lamas
