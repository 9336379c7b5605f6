#include "common/net/net_node.hpp"

#include <random>

#include <unistd.h>

#include "common/dds/profile.hpp"
#include "common/dds/waitset_loop.hpp"
#include "common/net/run_directory.hpp"

namespace lamas::protocol {}
namespace lamas::net {
using namespace lamas::protocol;  // NOLINT: the roles are built on the protocol core

namespace {

// A participant of run `options.run` (every run when it is empty: a monitor),
// its endpoints in that run's partition; created before any topic.
dds::Participant RunParticipant(const NodeOptions& options) {
  dds::Seat seat;
  if (!options.run.empty()) seat.user_data = RunUserData(options.run);
  dds::Participant participant(options.domain, dds::ResolveProfile(options.profile), SecurityFor(options), seat);
  participant.set_partition(options.run.empty() ? RunPartition("*") : RunPartition(options.run));
  return participant;
}

}  // namespace

NetNode::NetNode(const NodeOptions& options)
    : participant(RunParticipant(options)),
      game_spec(participant),
      tick(participant),
      action(participant),
      transition(participant),
      reinforcement(participant),
      shard(participant),
      store_stats(participant),
      heartbeat(participant),
      assignment(participant),
      episode_report(participant) {}

const dds::Topic<wire::ReinforcementBatch>& NetNode::reinforcement_of(int partition) {
  if (partition == 0) return reinforcement;
  auto it = partition_reinforcement_.find(partition);
  if (it == partition_reinforcement_.end()) {
    it = partition_reinforcement_
             .emplace(partition, dds::Topic<wire::ReinforcementBatch>(participant, dds::ReinforcementTopicName(partition)))
             .first;
  }
  return it->second;
}

std::uint64_t FreshIncarnation() {
  std::random_device device;
  return (std::uint64_t{device()} << 32) ^ device();
}

std::string DefaultProcessId(const std::string& prefix) {
  char host[128] = {};
  ::gethostname(host, sizeof(host) - 1);
  return prefix + "-" + host + "-" + std::to_string(::getpid());
}

}  // namespace lamas::net
