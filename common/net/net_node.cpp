#include "common/net/net_node.hpp"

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

std::optional<RunSpec> AwaitRunSpec(NetNode& node, StopSource& stop,
                                    const std::string& expect_game_hash, std::uint64_t run_id) {
  dds::Reader<wire::GameSpec> reader(node.game_spec);
  dds::WaitSetLoop loop;
  StopScope scope(stop, loop);
  loop.attach(reader);
  for (;;) {
    const dds::ReadySet ready = loop.wait(std::chrono::milliseconds(200));
    if (ready.stopped) return std::nullopt;
    for (const wire::GameSpec& sample : reader.take()) {
      if (run_id != 0 && sample.run_id() != run_id) continue;
      return FromGameSpec(sample, expect_game_hash);
    }
  }
}

bool IsFinalReport(const RunSpec& spec, const wire::EpisodeReport& report) {
  return report.run_id() == spec.run_id &&
         static_cast<std::int64_t>(report.episode()) + 1 >= spec.config.episodes;
}

std::string DefaultProcessId(const std::string& prefix) {
  char host[128] = {};
  ::gethostname(host, sizeof(host) - 1);
  return prefix + "-" + host + "-" + std::to_string(::getpid());
}

}  // namespace lamas::net
