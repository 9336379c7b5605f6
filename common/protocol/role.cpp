#include "common/protocol/role.hpp"

#include <array>

namespace lamas::protocol {

const char* TopicName(Topic topic) {
  static constexpr std::array<const char*, kNumTopics> kNames = {
      "game_spec", "tick", "action", "transition", "reinforcement",
      "shard", "store_stats", "heartbeat", "assignment", "episode_report"};
  return kNames[static_cast<std::size_t>(topic)];
}

const char* RoleName(RoleKind kind) {
  switch (kind) {
    case RoleKind::kReferee: return "referee";
    case RoleKind::kStore: return "store";
    case RoleKind::kAgent: return "agent";
    case RoleKind::kWalker: return "walker";
    case RoleKind::kMonitor: return "monitor";
  }
  return "?";
}

std::vector<Topic> TopicsReadBy(RoleKind kind, int partitions) {
  using T = Topic;
  static const std::vector<Topic> kReferee = {T::kAction, T::kShard, T::kStoreStats, T::kAssignment};
  static const std::vector<Topic> kStore = {T::kGameSpec, T::kReinforcement, T::kTick, T::kHeartbeat,
                                            T::kEpisodeReport, T::kTransition};
  static const std::vector<Topic> kAgent = {T::kGameSpec, T::kTick, T::kTransition, T::kShard,
                                            T::kEpisodeReport};
  static const std::vector<Topic> kWalker = {T::kGameSpec, T::kTick, T::kShard, T::kAssignment,
                                             T::kEpisodeReport};
  static const std::vector<Topic> kMonitor = {T::kGameSpec, T::kEpisodeReport, T::kStoreStats};
  switch (kind) {
    case RoleKind::kReferee: return kReferee;
    case RoleKind::kStore: {
      // A partition computes its dummy groups, when no walker does, from the
      // whole table: the other partitions' shards too.
      std::vector<Topic> topics = kStore;
      // Lockstep partitions wait for each other's ready_version (StoreStats).
      if (partitions > 1) {
        topics.push_back(T::kShard);
        topics.push_back(T::kStoreStats);
      }
      return topics;
    }
    case RoleKind::kAgent: return kAgent;
    case RoleKind::kWalker: return kWalker;
    case RoleKind::kMonitor: return kMonitor;
  }
  return kMonitor;
}

const std::vector<Topic>& TopicsWrittenBy(RoleKind kind) {
  using T = Topic;
  static const std::vector<Topic> kReferee = {T::kGameSpec, T::kTick, T::kTransition, T::kEpisodeReport};
  static const std::vector<Topic> kStore = {T::kShard, T::kStoreStats, T::kAssignment};
  static const std::vector<Topic> kAgent = {T::kAction, T::kReinforcement};
  static const std::vector<Topic> kWalker = {T::kReinforcement, T::kHeartbeat};
  static const std::vector<Topic> kNone = {};
  switch (kind) {
    case RoleKind::kReferee: return kReferee;
    case RoleKind::kStore: return kStore;
    case RoleKind::kAgent: return kAgent;
    case RoleKind::kWalker: return kWalker;
    case RoleKind::kMonitor: return kNone;
  }
  return kNone;
}

}  // namespace lamas::protocol
