// File: sim_disk.hpp
// The store host's disk in the simulator: the checkpoint file (with its
// `.prev` backup), the append-only episode log and the step log of
// common/persistence, kept as the messages a CheckpointWrite carries. A
// process crash keeps every write (the page cache survives it); a power loss
// of the host keeps only what was synced: the logs back to their last synced
// length, the checkpoint back to the last synced one.
//
//   SimDisk disk;
//   disk.execute(write);                      // the store's CheckpointWrite
//   disk.power_loss();
//   std::optional<protocol::Resumed> r = disk.resumable();   // what a restart reads
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "common/protocol/machines.hpp"
#include "common/protocol/role.hpp"

namespace lamas::sim {

class SimDisk {
 public:
  // Appends the records, then replaces the checkpoint atomically (the
  // previous one becomes the backup) and empties the step log, or appends the
  // step's record to it; `sync` makes all of it durable.
  void execute(const protocol::CheckpointWrite& write);
  void power_loss();
  // A store process opens the log keeping its first `keep` records (0: a
  // fresh run starts it afresh; a resumed one keeps its checkpoint's).
  void open_log(std::uint64_t keep);

  // The newest checkpoint with the step log replayed over it (ReplayStepLog,
  // as the real loader does) and the episode log's first episodes_in_log()
  // records filled in; nullopt before the first write.
  std::optional<protocol::Resumed> resumable() const;

  std::uint64_t writes() const { return writes_; }
  std::size_t log_records() const { return log_.size(); }

 private:
  std::vector<proto::EpisodeRecord> log_;
  std::size_t log_synced_ = 0;
  std::optional<proto::StoreCheckpoint> current_;
  std::optional<proto::StoreCheckpoint> previous_;
  std::optional<proto::StoreCheckpoint> synced_;  // what a power loss goes back to
  std::vector<proto::StepRecord> steps_;
  std::vector<proto::StepRecord> steps_synced_;
  bool full_since_sync_ = false;  // steps_synced_ is not a prefix of steps_
  std::uint64_t writes_ = 0;
};

}  // namespace lamas::sim
