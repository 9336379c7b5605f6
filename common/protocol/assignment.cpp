#include "common/protocol/assignment.hpp"

namespace lamas::protocol {

bool WalkerRoster::seen(const std::string& walker, Clock::time_point now) {
  const bool added = last_seen_.find(walker) == last_seen_.end();
  last_seen_[walker] = now;
  return added;
}

bool WalkerRoster::lost(const std::string& walker) { return last_seen_.erase(walker) > 0; }

bool WalkerRoster::expire(Clock::time_point now) {
  bool changed = false;
  for (auto it = last_seen_.begin(); it != last_seen_.end();) {
    if (now - it->second > timeout_) {
      it = last_seen_.erase(it);
      changed = true;
    } else {
      ++it;
    }
  }
  return changed;
}

std::vector<std::string> WalkerRoster::live() const {
  std::vector<std::string> ids;
  for (const auto& [id, when] : last_seen_) ids.push_back(id);
  return ids;
}

std::map<std::string, std::vector<int>> AssignGroups(const std::vector<int>& group_partition, int partitions,
                                                     const std::vector<std::string>& walkers) {
  std::map<std::string, std::vector<int>> out;
  for (const std::string& w : walkers) out[w];
  if (walkers.empty()) return out;
  const std::size_t W = walkers.size();
  const auto K = static_cast<std::size_t>(partitions);
  // The walkers serving each partition: with at least as many walkers as
  // partitions, walker w serves partition w mod K; with fewer, partition p is
  // served by walker p mod W.
  std::vector<std::vector<std::size_t>> serving(K);
  if (W >= K) {
    for (std::size_t w = 0; w < W; ++w) serving[w % K].push_back(w);
  } else {
    for (std::size_t p = 0; p < K; ++p) serving[p].push_back(p % W);
  }
  std::vector<std::size_t> next(K, 0);
  for (std::size_t g = 0; g < group_partition.size(); ++g) {
    const auto p = static_cast<std::size_t>(group_partition[g]);
    const std::vector<std::size_t>& mine = serving[p];
    out[walkers[mine[next[p]++ % mine.size()]]].push_back(static_cast<int>(g));
  }
  return out;
}

}  // namespace lamas::protocol
