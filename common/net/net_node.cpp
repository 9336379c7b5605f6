#include "common/net/net_node.hpp"

#include <random>

#include <unistd.h>

#include "common/dds/profile.hpp"
#include "common/dds/waitset_loop.hpp"

namespace lamas::protocol {}
namespace lamas::net {
using namespace lamas::protocol;  // NOLINT: the roles are built on the protocol core

NetNode::NetNode(const NodeOptions& options)
    : participant(options.domain, dds::ResolveProfile(options.profile), SecurityFor(options)),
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
