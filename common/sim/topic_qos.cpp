#include "common/sim/topic_qos.hpp"

#include <array>
#include <functional>
#include <string_view>

#include "common/protocol/report_history.hpp"

namespace lamas::sim {
namespace {

using protocol::Topic;

constexpr TopicQos kState{.durable = true};
constexpr TopicQos kStream{.depth = 1024};

// Indexed by Topic, as kPolicies in common/dds/qos.cpp.
const std::array<TopicQos, protocol::kNumTopics> kQos = {{
    /*kGameSpec=*/kState,
    /*kTick=*/kStream,
    /*kAction=*/{.keyed = true, .depth = 16},
    /*kTransition=*/kStream,
    /*kReinforcement=*/{.keyed = true, .keep_all = true},
    /*kShard=*/{.keyed = true, .durable = true},
    /*kStoreStats=*/{.keyed = true, .durable = true},
    /*kHeartbeat=*/{.keyed = true, .reliable = false, .liveliness_lease = Ms(1000)},
    /*kAssignment=*/{.keyed = true, .durable = true},
    /*kEpisodeReport=*/{.durable = true, .depth = protocol::kEpisodeReportHistory},
}};

template <std::size_t N>
std::uint64_t HashText(const eprosima::fastrtps::fixed_string<N>& text) {
  return std::hash<std::string_view>()(std::string_view(text.c_str(), text.size())) | 1;
}

}  // namespace

const TopicQos& QosOf(Topic topic) { return kQos[static_cast<std::size_t>(topic)]; }

std::uint64_t InstanceOf(const protocol::Payload& payload) {
  switch (protocol::TopicOf(payload)) {
    case Topic::kAction:
      return std::get<wire::AgentAction>(payload).agent() + 1;
    case Topic::kReinforcement:
      return HashText(std::get<wire::ReinforcementBatch>(payload).source());
    case Topic::kShard:
      return std::get<wire::AutomatonShard>(payload).shard() + 1;
    case Topic::kStoreStats:
      return std::get<wire::StoreStats>(payload).partition() + 1;
    case Topic::kHeartbeat:
      return HashText(std::get<wire::WalkerHeartbeat>(payload).walker());
    case Topic::kAssignment:
      return HashText(std::get<wire::WalkerAssignment>(payload).walker());
    default:
      return 0;
  }
}

std::string InstanceKeyText(const protocol::Payload& payload) {
  switch (protocol::TopicOf(payload)) {
    case Topic::kAction:
      return std::to_string(std::get<wire::AgentAction>(payload).agent());
    case Topic::kReinforcement:
      return std::get<wire::ReinforcementBatch>(payload).source().to_string();
    case Topic::kShard:
      return std::to_string(std::get<wire::AutomatonShard>(payload).shard());
    case Topic::kStoreStats:
      return std::to_string(std::get<wire::StoreStats>(payload).partition());
    case Topic::kHeartbeat:
      return std::get<wire::WalkerHeartbeat>(payload).walker().to_string();
    case Topic::kAssignment:
      return std::get<wire::WalkerAssignment>(payload).walker().to_string();
    default:
      return "";
  }
}

}  // namespace lamas::sim
