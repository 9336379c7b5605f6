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

std::map<std::string, std::vector<int>> AssignGroups(int num_groups,
                                                     const std::vector<std::string>& walkers) {
  std::map<std::string, std::vector<int>> out;
  for (const std::string& w : walkers) out[w];
  if (walkers.empty()) return out;
  for (int g = 0; g < num_groups; ++g) out[walkers[g % walkers.size()]].push_back(g);
  return out;
}

}  // namespace lamas::protocol
