// File: step_log.hpp
// The lockstep store's write-ahead log of steps, `<checkpoint>.steps`, beside
// the checkpoint: a full checkpoint (checkpoint.hpp) rewrites the whole table,
// its file and its backup's inodes every time, which on a small table was a
// quarter of the main job's speed. Between full checkpoints the store appends
// one proto::StepRecord per applied step instead (the fields of the checkpoint
// it would have written that a step changes, and the probabilities of the
// automata that step changed), framed like the episode log:
//   payload length (u32 LE) | SHA-256 of the payload (32 bytes) | proto::StepRecord
// A full checkpoint empties the log after it is written. The loader
// (LoadLatestCheckpoint) replays the records that follow the checkpoint it
// loaded, in order, so every consumer (a restarted store, a resumed referee,
// `lamas launch --resume`) sees the checkpoint of the last step logged. A torn
// last frame (a crash inside the append) ends the log; the writer cuts it off
// before it appends.
//
//   StepLogWriter steps(StepLogPathFor(path));
//   steps.append(record);          // each step between full checkpoints
//   steps.restart();               // after a full checkpoint
//   int n = ReplayStepLog(checkpoint, ReadStepLog(StepLogPathFor(path)));
#pragma once

#include <string>
#include <vector>

#include "common/persistence/file_io.hpp"
#include "common/proto/checkpoint.pb.h"

namespace lamas {

std::string StepLogPathFor(const std::string& checkpoint_path);  // path + ".steps"

// The sound records from the start of the log at `path` (none when it is
// missing); reading stops at the first truncated or corrupted frame. A crash
// can tear only the last frame; when an unsound frame has more of the log
// after it, `damage` (when given) says so, naming the record and the command
// that cuts the log before it, else it is "".
std::vector<proto::StepRecord> ReadStepLog(const std::string& path, std::string* damage = nullptr);

// Applies to `checkpoint` the records that follow it: the one whose header's
// version is the checkpoint's plus one, then the next, and so on, each taking
// the run's constants from it; records at or below its version are skipped (a
// full checkpoint written after them), and replay stops at a gap or at a
// record of another run or one that does not fit the table. Returns how many
// were applied.
int ReplayStepLog(proto::StoreCheckpoint& checkpoint,
                  const std::vector<proto::StepRecord>& records);

class StepLogWriter {
 public:
  // Keeps the sound records of the log at `path` and appends after them.
  explicit StepLogWriter(std::string path);

  void append(const proto::StepRecord& record);
  // Empties the log: the full checkpoint just written holds every step in it.
  void restart();
  // fsync: the appended records survive a power loss too.
  void sync();

 private:
  std::string path_;
  Fd fd_;
  bool empty_ = true;
};

}  // namespace lamas
