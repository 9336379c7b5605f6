#include "common/sim/sim_disk.hpp"

#include <algorithm>

#include "common/persistence/step_log.hpp"

namespace lamas::sim {

void SimDisk::execute(const protocol::CheckpointWrite& write) {
  log_.insert(log_.end(), write.append.begin(), write.append.end());
  if (write.step) {
    steps_.push_back(*write.step);
  } else {
    previous_ = std::move(current_);
    current_ = write.checkpoint;
    steps_.clear();
    full_since_sync_ = true;
  }
  if (write.sync) {
    log_synced_ = log_.size();
    synced_ = current_;
    // The synced records are a prefix of the log unless a full checkpoint emptied it since.
    if (full_since_sync_) {
      steps_synced_ = steps_;
      full_since_sync_ = false;
    } else {
      steps_synced_.insert(steps_synced_.end(),
                           steps_.begin() + static_cast<std::ptrdiff_t>(steps_synced_.size()),
                           steps_.end());
    }
  }
  ++writes_;
}

void SimDisk::open_log(std::uint64_t keep) {
  if (keep < log_.size()) log_.resize(keep);
  log_synced_ = std::min(log_synced_, log_.size());
}

void SimDisk::power_loss() {
  log_.resize(log_synced_);
  current_ = synced_;
  previous_.reset();
  steps_ = steps_synced_;
  full_since_sync_ = false;
}

std::optional<protocol::Resumed> SimDisk::resumable() const {
  const std::optional<proto::StoreCheckpoint>& c = current_ ? current_ : previous_;
  if (!c) return std::nullopt;
  protocol::Resumed resumed{*c};
  ReplayStepLog(resumed.checkpoint, steps_);
  const proto::StoreCheckpoint& latest = resumed.checkpoint;
  const auto n = std::min<std::uint64_t>(latest.episodes_in_log(), log_.size());
  if (latest.episodes_in_log() > 0) {
    resumed.checkpoint.clear_episodes();
    for (std::uint64_t i = 0; i < n; ++i) *resumed.checkpoint.add_episodes() = log_[i];
  }
  return resumed;
}

}  // namespace lamas::sim
