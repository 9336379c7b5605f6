// File: assignment.hpp
// Who computes which dummy groups (design section 2: walkers join and leave at
// any time). Walkers announce themselves on the heartbeat topic; the roster
// keeps the live ones (a heartbeat within `timeout`, and DDS liveliness not
// lost); the assignment gives each partition's dummy groups to the walkers
// serving that partition (AssignGroups). Because every draw is keyed by (step, actor, agent) (S7), who
// computes a group never changes what it computes.
//
//   WalkerRoster roster(std::chrono::milliseconds(1500));
//   if (roster.seen("walker-a", now) || roster.expire(now))
//     for (const auto& [walker, groups] : AssignGroups(group_partition, K, roster.live())) ...
#pragma once

#include <chrono>
#include <map>
#include <string>
#include <vector>

namespace lamas::protocol {

class WalkerRoster {
 public:
  using Clock = std::chrono::steady_clock;
  explicit WalkerRoster(std::chrono::milliseconds timeout) : timeout_(timeout) {}

  // Each returns true when the set of live walkers changed.
  bool seen(const std::string& walker, Clock::time_point now);
  bool lost(const std::string& walker);
  bool expire(Clock::time_point now);

  // Sorted by id.
  std::vector<std::string> live() const;
  std::size_t size() const { return last_seen_.size(); }

 private:
  std::chrono::milliseconds timeout_;
  std::map<std::string, Clock::time_point> last_seen_;
};

// Dummy group g stands on a state of store partition group_partition[g]
// (of `partitions`). Each walker serves one partition (walker w, in id order,
// partition w mod K) or, with fewer walkers than partitions, several (partition
// p goes to walker p mod W); a partition's groups go round robin to the
// walkers serving it. So a walker's updates go to one partition, or to as few
// as the walker count allows. With one partition group g goes to walker
// g mod W. Every walker gets an entry.
std::map<std::string, std::vector<int>> AssignGroups(const std::vector<int>& group_partition, int partitions,
                                                     const std::vector<std::string>& walkers);

}  // namespace lamas::protocol
