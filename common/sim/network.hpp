// File: network.hpp
// The simulated DDS domain: who is matched with whom, and when and whether
// each sample reaches each reader, honouring the topic's QoS (topic_qos.hpp)
// under the faults of a LinkModel.
//
//   * Discovery: two live endpoints match `discovery` after the later of them
//     came up. A sample reaches only matched readers; a durable writer's
//     history (keep-last depth per instance) is replayed to a reader when they
//     match, so a late joiner gets the retained samples and nothing volatile.
//   * Delay: per host pair, plus uniform jitter, plus rare spikes (`delayed`).
//   * Loss: a best-effort sample is dropped; a reliable one is repaired after
//     kRepairDelay periods (`retransmitted`), unless by then the writer has
//     written `depth` newer samples of its instance (keep-last overwrote it:
//     `dropped`) or died. Keep-all samples are always repaired.
//   * Order: a reliable writer->reader stream is delivered in write order
//     (each sample no earlier than the one before it); best-effort samples
//     may overtake each other, and samples of different writers interleave
//     as their delays fall (`reordered`: a reader gets a sample before one of
//     the same topic sent to it earlier).
//   * Duplication: a second copy (reliable: right behind the first, so the
//     stream stays in order; best-effort: anywhere).
//   * Partitions between two hosts for a while: best-effort samples are lost,
//     reliable ones wait for the heal; a partition longer than a liveliness
//     lease makes the reader see the writer's instances go NOT_ALIVE.
//   * Liveliness: when a writer with a lease (walker heartbeats) dies, its
//     readers get InstanceGone for its instances one lease later (unless a new
//     writer took the instance over); a reader counts the matched writers of a
//     topic (WritersMatched), and loses a dead one a participant lease later.
//
//   Network net(queue, rng, LinkModel{}, counts);
//   const int h = net.add_host();
//   net.add_endpoint(h, ReadMask({Topic::kTick}), WriteMask({Topic::kAction}));
//   net.up(node, incarnation, now);
//   net.publish(node, std::move(payload), now);
#pragma once

#include <cstdint>
#include <deque>
#include <functional>
#include <initializer_list>
#include <map>
#include <memory>
#include <unordered_map>
#include <utility>
#include <vector>

#include "common/protocol/role.hpp"
#include "common/sim/event_queue.hpp"
#include "common/sim/fault_counts.hpp"
#include "common/sim/sim_rng.hpp"
#include "common/sim/topic_qos.hpp"

namespace lamas::sim {

using protocol::Payload;
using protocol::Topic;
using protocol::WriterId;

using TopicMask = std::uint16_t;
TopicMask MaskOf(std::initializer_list<Topic> topics);
TopicMask MaskOf(const std::vector<Topic>& topics);
inline bool Has(TopicMask mask, Topic topic) { return (mask >> static_cast<int>(topic)) & 1u; }

struct LinkModel {
  Time same_host = Us(40);       // one-way latency between endpoints of one host
  Time other_host = Us(150);     // ... of two hosts (unless set_latency says otherwise)
  Time jitter = Us(100);         // uniform extra latency per sample
  double spike = 0.0;            // chance of a latency spike
  Time spike_max = Ms(40);
  double loss = 0.0;             // chance a sample is lost on the wire
  double duplicate = 0.0;        // chance of a second copy
  double reorder = 0.0;          // best-effort: chance of an extra delay that reorders
  Time reorder_max = Ms(3);
  Time discovery = Ms(20);       // from both ends up to matched
  Time participant_lease = Ms(2000);  // a dead participant's writers unmatched after this
};

// One writer of one process incarnation on one topic (role.hpp: a restarted
// process writes with new ids).
// Nodes and incarnations below 2^16: the id fits in 40 bits.
constexpr WriterId WriterOf(std::uint32_t node, std::uint32_t incarnation, Topic topic) {
  return (static_cast<WriterId>(node + 1) << 24) | (static_cast<WriterId>(incarnation & 0xffffu) << 8) |
         static_cast<WriterId>(topic);
}
constexpr std::uint32_t NodeOfWriter(WriterId writer) { return static_cast<std::uint32_t>(writer >> 24) - 1; }
constexpr std::uint32_t IncarnationOfWriter(WriterId writer) {
  return static_cast<std::uint32_t>((writer >> 8) & 0xffffu);
}
constexpr Topic TopicOfWriter(WriterId writer) { return static_cast<Topic>(writer & 0xffu); }

class Network {
 public:
  Network(EventQueue& queue, SimRng rng, LinkModel model, FaultCounts& counts);

  int add_host();
  void set_latency(int host_a, int host_b, Time one_way);
  // Endpoints are numbered like the cluster's nodes.
  // `partition` >= 0: a store partition's endpoint, which reads only the
  // reinforcement batches addressed to it (production: its own topic).
  int add_endpoint(int host, TopicMask reads, TopicMask writes, int partition = -1);
  int host_of(int node) const { return endpoints_[node].host; }
  int num_hosts() const { return num_hosts_; }
  const LinkModel& model() const { return model_; }
  LinkModel& model() { return model_; }

  // The endpoint's process (incarnation) is up: discovery with every live endpoint begins.
  void up(int node, std::uint32_t incarnation, Time now);
  // Its process is gone: nothing reaches it, its writers and their history
  // are gone, and its readers hear of it a lease later.
  void down(int node, Time now);
  bool is_up(int node) const { return endpoints_[node].up; }
  std::uint32_t incarnation(int node) const { return endpoints_[node].incarnation; }

  void partition(int host_a, int host_b, Time from, Time until);
  bool partitioned(int host_a, int host_b, Time at) const;

  // A scenario's rule: true when this sample from `from` to `to` is lost on
  // the wire (as a loss fault: best-effort dropped, reliable repaired).
  using LossRule = std::function<bool(int from, int to, const Payload& payload)>;
  void set_loss_rule(LossRule rule) { loss_rule_ = std::move(rule); }

  // Sends `payload` from `node` (its current incarnation) to every matched reader.
  void publish(int node, Payload payload, Time now);

  // At a kDeliver event: whether the sample really reaches the node now.
  bool admit(const Event& event);
  // At a kMatch event: true when the pair is matched now (durable history replayed).
  bool match(const Event& event, Time now);
  // Matched live writers of `topic` that `reader` sees.
  int matched_writers(int reader, Topic topic) const;
  // At a kLivelinessLost event: the keys of the instances `event.node` must
  // now see NOT_ALIVE (maybe none), on the writer's topic.
  std::vector<std::string> instances_gone(const Event& event, Time now) const;

 private:
  struct Endpoint {
    int host = 0;
    TopicMask reads = 0;
    TopicMask writes = 0;
    bool up = false;
    std::uint32_t incarnation = 0;
    int partition = -1;
  };
  struct Retained {
    std::uint64_t serial;
    std::shared_ptr<const Payload> payload;
  };
  struct History {
    Topic topic;
    std::map<std::uint64_t, std::deque<Retained>> instances;
  };
  struct LeaseInstance {
    std::uint64_t instance;
    std::string key;
  };

  Time latency(int host_a, int host_b) const { return latency_[host_a * num_hosts_ + host_b]; }
  bool matched(int a, int b) const { return matched_[a * capacity_ + b] != 0; }
  void set_matched(int a, int b, bool value);
  void grow(int nodes);
  // Schedules the sample's delivery from `from` to `to`, with the link's faults.
  void send(int from, int to, WriterId writer, std::uint64_t serial,
            const std::shared_ptr<const Payload>& payload, Time now, std::uint8_t flags);
  void replay(int from, int to, Time now);
  void notice_liveliness(int reader, int writer_node, WriterId writer, Time at, std::uint8_t flags);

  EventQueue& queue_;
  LossRule loss_rule_;
  SimRng rng_;
  LinkModel model_;
  FaultCounts& counts_;
  int num_hosts_ = 0;
  std::vector<Time> latency_;
  std::vector<Time> partitioned_until_;
  std::vector<Endpoint> endpoints_;
  int capacity_ = 0;
  std::vector<std::uint8_t> matched_;
  std::vector<std::vector<int>> readers_of_;  // by topic
  std::unordered_map<std::uint64_t, Time> stream_last_;        // (writer, reader) -> last delivery
  std::vector<Time> reader_topic_last_;                        // (reader, topic) -> last delivery
  struct PairHash {
    std::size_t operator()(const std::pair<WriterId, std::uint64_t>& p) const {
      return static_cast<std::size_t>(Mix64(p.first * 0x9e3779b97f4a7c15ull ^ p.second));
    }
  };
  std::unordered_map<std::pair<WriterId, std::uint64_t>, std::uint64_t, PairHash> serials_;  // samples written per instance
  std::unordered_map<WriterId, History> histories_;            // durable writers
  std::unordered_map<WriterId, std::vector<LeaseInstance>> leased_;  // writers with a liveliness lease
};

}  // namespace lamas::sim
