#include "common/sim/sim_disk.hpp"

#include <algorithm>

namespace lamas::sim {

void SimDisk::execute(const protocol::CheckpointWrite& write) {
  log_.insert(log_.end(), write.append.begin(), write.append.end());
  previous_ = std::move(current_);
  current_ = write.checkpoint;
  if (write.sync) {
    log_synced_ = log_.size();
    synced_ = current_;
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
}

std::optional<protocol::Resumed> SimDisk::resumable() const {
  const std::optional<proto::StoreCheckpoint>& c = current_ ? current_ : previous_;
  if (!c) return std::nullopt;
  protocol::Resumed resumed{*c};
  const auto n = std::min<std::uint64_t>(c->episodes_in_log(), log_.size());
  if (c->episodes_in_log() > 0) {
    resumed.checkpoint.clear_episodes();
    for (std::uint64_t i = 0; i < n; ++i) *resumed.checkpoint.add_episodes() = log_[i];
  }
  return resumed;
}

}  // namespace lamas::sim
