// File: recovery_support.hpp
// What the recovery tests share: the real executables' paths, a run's
// processes in a net::ProcessGroup (stopped, reaped and their dead SHM files
// cleaned on scope exit, also when an assertion fails), the child of a
// `lamas launch` that plays a role (found under /proc by its parent's pid,
// never by name alone), the store's checkpoint as it is on disk, and the
// uninterrupted in-process run's table hash.
//
//   RunUnderTest run("lockstep");
//   run.group.start("launch", kLamas, {"launch", ...}, run.log("launch"));
//   ASSERT_TRUE(WaitUntil([&] { return CheckpointStep(run.checkpoint()) >= 40; }, seconds(60)));
//   ::kill(ChildOf(run.group.pid_of("launch"), "lamas-store"), SIGKILL);
#pragma once

#include <sys/types.h>

#include <chrono>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "common/net/process_group.hpp"
#include "common/proto/checkpoint.pb.h"
#include "tests/support/command_runner.hpp"

namespace lamas::testing {

inline const std::string kLamas = LAMAS_BIN;
inline const std::string kBinDir = LAMAS_BIN_DIR;

// A scratch directory and the processes of one run in it.
struct RunUnderTest {
  RunUnderTest();
  ~RunUnderTest();
  RunUnderTest(const RunUnderTest&) = delete;
  RunUnderTest& operator=(const RunUnderTest&) = delete;

  std::string log(const std::string& name) const { return dir.path() + "/" + name + ".log"; }
  std::string out() const { return dir.path() + "/out"; }
  std::string checkpoint() const { return out() + "/store.ckpt"; }
  std::string domain() const;

  TempDir dir;
  net::ProcessGroup group;
};

// The run flags every recovery run uses (GG1, a fixed seed).
std::vector<std::string> RunFlags(int episodes);

// The pid of the child of `parent` whose executable is `program` (e.g.
// "lamas-store"), or -1.
pid_t ChildOf(pid_t parent, const std::string& program);
// ... whose command line also holds the argument `arg` (e.g. "1/2" for a
// store partition), or -1.
pid_t ChildOfWithArg(pid_t parent, const std::string& program, const std::string& arg);

// The threads' stacks of every child of `parent` (gdb, when installed; ""
// otherwise): a stalled multi-process run shows where each process waits.
std::string ChildStacks(pid_t parent);

bool WaitUntil(const std::function<bool()>& done, std::chrono::milliseconds timeout);

// The checkpoint at `path` (or its .prev), or nullopt.
std::optional<proto::StoreCheckpoint> ReadCheckpoint(const std::string& path);
// Its version, or -1 when there is none yet.
std::int64_t CheckpointVersion(const std::string& path);

// table_sha256 of `lamas train --runs 1` with these run flags; with `out`,
// its outputs (episodes.csv, ...) are written there.
std::string UninterruptedTableSha(int episodes, const std::string& out = "");

// episodes.csv without its last column (nash_path, which a resumed referee
// judges only from the resumed episodes on).
std::string EpisodeMetrics(const std::string& csv_path);

// The number of times `needle` occurs in `text`.
int Occurrences(const std::string& text, const std::string& needle);

}  // namespace lamas::testing
