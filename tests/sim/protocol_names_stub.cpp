// TEMPORARY until the lead's common/protocol/role.cpp lands (then deleted).
#include "common/protocol/role.hpp"

namespace lamas::protocol {
const char* TopicName(Topic topic) {
  static const char* const kNames[] = {"game_spec", "tick", "action", "transition", "reinforcement",
                                       "shard", "store_stats", "heartbeat", "assignment", "episode_report"};
  return kNames[static_cast<int>(topic)];
}
}  // namespace lamas::protocol
