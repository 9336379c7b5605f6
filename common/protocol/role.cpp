#include "common/protocol/role.hpp"

#include <array>

namespace lamas::protocol {

const char* TopicName(Topic topic) {
  static constexpr std::array<const char*, kNumTopics> kNames = {
      "game_spec", "tick", "action", "transition", "reinforcement",
      "shard", "store_stats", "heartbeat", "assignment", "episode_report"};
  return kNames[static_cast<std::size_t>(topic)];
}

void FoldNextTicks(Outbox& out, std::size_t from) {
  std::vector<Effect>& effects = out.effects;
  wire::Transition* open = nullptr;  // the last Transition that holds no Tick yet
  std::size_t kept = from;
  for (std::size_t i = from; i < effects.size(); ++i) {
    auto* payload = std::get_if<Payload>(&effects[i]);
    auto* tick = payload != nullptr ? std::get_if<wire::Tick>(payload) : nullptr;
    if (tick != nullptr && open != nullptr && open->run_id() == tick->run_id() &&
        open->step() + 1 == tick->step()) {
      open->next_tick().push_back(std::move(*tick));
      open = nullptr;
      continue;  // folded: the effect goes
    }
    if (kept != i) effects[kept] = std::move(effects[i]);
    auto* moved = std::get_if<Payload>(&effects[kept]);
    auto* transition = moved != nullptr ? std::get_if<wire::Transition>(moved) : nullptr;
    if (transition != nullptr) open = transition->next_tick().empty() ? transition : nullptr;
    ++kept;
  }
  effects.erase(effects.begin() + static_cast<std::ptrdiff_t>(kept), effects.end());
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
  // Walkers read Transitions for the Ticks they carry (FoldNextTicks).
  static const std::vector<Topic> kWalker = {T::kGameSpec, T::kTick,       T::kTransition,
                                             T::kShard,    T::kAssignment, T::kEpisodeReport};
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
