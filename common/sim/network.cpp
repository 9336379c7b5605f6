#include "common/sim/network.hpp"

#include <algorithm>

#include "common/core/error.hpp"

namespace lamas::sim {
namespace {

std::uint64_t StreamKey(WriterId writer, int reader) {
  return (writer << 20) | static_cast<std::uint64_t>(reader);
}

// kLivelinessLost flags: why the reader may lose the writer.
constexpr std::uint8_t kWriterDied = 1;
constexpr std::uint8_t kPartitionLasted = 2;

}  // namespace

TopicMask MaskOf(std::initializer_list<Topic> topics) {
  TopicMask mask = 0;
  for (Topic t : topics) mask |= static_cast<TopicMask>(1u << static_cast<int>(t));
  return mask;
}

TopicMask MaskOf(const std::vector<Topic>& topics) {
  TopicMask mask = 0;
  for (Topic t : topics) mask |= static_cast<TopicMask>(1u << static_cast<int>(t));
  return mask;
}

Network::Network(EventQueue& queue, SimRng rng, LinkModel model, FaultCounts& counts)
    : queue_(queue), rng_(rng), model_(model), counts_(counts), readers_of_(protocol::kNumTopics) {}

int Network::add_host() {
  const int n = num_hosts_ + 1;
  std::vector<Time> latency(static_cast<std::size_t>(n * n));
  std::vector<Time> until(static_cast<std::size_t>(n * n), Time(0));
  for (int a = 0; a < n; ++a) {
    for (int b = 0; b < n; ++b) {
      const bool old = a < num_hosts_ && b < num_hosts_;
      latency[a * n + b] = old ? latency_[a * num_hosts_ + b] : (a == b ? model_.same_host : model_.other_host);
      until[a * n + b] = old ? partitioned_until_[a * num_hosts_ + b] : Time(0);
    }
  }
  latency_ = std::move(latency);
  partitioned_until_ = std::move(until);
  num_hosts_ = n;
  return n - 1;
}

void Network::set_latency(int host_a, int host_b, Time one_way) {
  latency_[host_a * num_hosts_ + host_b] = one_way;
  latency_[host_b * num_hosts_ + host_a] = one_way;
}

void Network::grow(int nodes) {
  if (nodes <= capacity_) return;
  const int capacity = std::max(nodes, 2 * capacity_ + 8);
  std::vector<std::uint8_t> matched(static_cast<std::size_t>(capacity * capacity), 0);
  for (int a = 0; a < capacity_; ++a) {
    for (int b = 0; b < capacity_; ++b) matched[a * capacity + b] = matched_[a * capacity_ + b];
  }
  matched_ = std::move(matched);
  capacity_ = capacity;
}

int Network::add_endpoint(int host, TopicMask reads, TopicMask writes, int partition) {
  LAMAS_CHECK(host >= 0 && host < num_hosts_, "a known host");
  const int node = static_cast<int>(endpoints_.size());
  LAMAS_CHECK(node < 0xffff, "fewer than 65535 nodes");
  endpoints_.push_back(Endpoint{host, reads, writes, false, 0, partition});
  reader_topic_last_.resize(endpoints_.size() * protocol::kNumTopics, Time(0));
  grow(node + 1);
  for (int t = 0; t < protocol::kNumTopics; ++t) {
    if (Has(reads, static_cast<Topic>(t))) readers_of_[t].push_back(node);
  }
  return node;
}

void Network::set_matched(int a, int b, bool value) {
  matched_[a * capacity_ + b] = value ? 1 : 0;
  matched_[b * capacity_ + a] = value ? 1 : 0;
}

void Network::up(int node, std::uint32_t incarnation, Time now) {
  Endpoint& e = endpoints_[node];
  e.up = true;
  e.incarnation = incarnation;
  for (int other = 0; other < static_cast<int>(endpoints_.size()); ++other) {
    if (other == node || !endpoints_[other].up) continue;
    Event match;
    match.at = now + model_.discovery + rng_.between(Time(0), model_.discovery / 2);
    match.kind = EventKind::kMatch;
    match.node = static_cast<std::uint32_t>(node);
    match.incarnation = incarnation;
    match.other = static_cast<std::uint32_t>(other);
    match.other_incarnation = endpoints_[other].incarnation;
    queue_.push(std::move(match));
  }
}

void Network::down(int node, Time now) {
  Endpoint& e = endpoints_[node];
  if (!e.up) return;
  for (int t = 0; t < protocol::kNumTopics; ++t) {
    const WriterId writer = WriterOf(static_cast<std::uint32_t>(node), e.incarnation, static_cast<Topic>(t));
    histories_.erase(writer);
    if (!Has(e.writes, static_cast<Topic>(t))) continue;
    for (int reader : readers_of_[t]) {
      if (reader == node || !matched(node, reader)) continue;
      notice_liveliness(reader, node, writer, now + (QosOf(static_cast<Topic>(t)).liveliness_lease > Time(0)
                                                         ? QosOf(static_cast<Topic>(t)).liveliness_lease
                                                         : model_.participant_lease),
                        kWriterDied);
    }
  }
  for (int other = 0; other < static_cast<int>(endpoints_.size()); ++other) set_matched(node, other, false);
  e.up = false;
}

void Network::notice_liveliness(int reader, int writer_node, WriterId writer, Time at, std::uint8_t flags) {
  Event notice;
  notice.at = at;
  notice.kind = EventKind::kLivelinessLost;
  notice.flags = flags;
  notice.node = static_cast<std::uint32_t>(reader);
  notice.incarnation = endpoints_[reader].incarnation;
  notice.other = static_cast<std::uint32_t>(writer_node);
  notice.writer = writer;
  queue_.push(std::move(notice));
}

void Network::partition(int host_a, int host_b, Time from, Time until) {
  Time& a = partitioned_until_[host_a * num_hosts_ + host_b];
  a = std::max(a, until);
  partitioned_until_[host_b * num_hosts_ + host_a] = a;
  // Readers across the cut lose the writers with a lease once it lasts that long.
  for (int t = 0; t < protocol::kNumTopics; ++t) {
    const Time lease = QosOf(static_cast<Topic>(t)).liveliness_lease;
    if (lease <= Time(0) || until - from <= lease) continue;
    for (int w = 0; w < static_cast<int>(endpoints_.size()); ++w) {
      const Endpoint& writer = endpoints_[w];
      if (!writer.up || !Has(writer.writes, static_cast<Topic>(t))) continue;
      if (writer.host != host_a && writer.host != host_b) continue;
      const int far = writer.host == host_a ? host_b : host_a;
      for (int reader : readers_of_[t]) {
        if (endpoints_[reader].host != far || !endpoints_[reader].up) continue;
        notice_liveliness(reader, w, WriterOf(static_cast<std::uint32_t>(w), writer.incarnation, static_cast<Topic>(t)),
                          from + lease, kPartitionLasted);
      }
    }
  }
}

bool Network::partitioned(int host_a, int host_b, Time at) const {
  return at < partitioned_until_[host_a * num_hosts_ + host_b];
}

void Network::publish(int node, Payload payload, Time now) {
  const Endpoint& e = endpoints_[node];
  const Topic topic = protocol::TopicOf(payload);
  const TopicQos& qos = QosOf(topic);
  const WriterId writer = WriterOf(static_cast<std::uint32_t>(node), e.incarnation, topic);
  auto shared = std::make_shared<const Payload>(std::move(payload));
  const std::uint64_t instance = qos.keyed ? InstanceOf(*shared) : 0;
  const std::uint64_t serial = ++serials_[{writer, instance}];
  if (qos.durable) {
    History& history = histories_.try_emplace(writer, History{topic, {}}).first->second;
    std::deque<Retained>& kept = history.instances[instance];
    kept.push_back(Retained{serial, shared});
    while (static_cast<int>(kept.size()) > qos.depth) kept.pop_front();
  }
  if (qos.liveliness_lease > Time(0)) {
    std::vector<LeaseInstance>& held = leased_[writer];
    if (std::none_of(held.begin(), held.end(), [&](const LeaseInstance& l) { return l.instance == instance; })) {
      held.push_back(LeaseInstance{instance, InstanceKeyText(*shared)});
    }
  }
  const auto* batch = std::get_if<wire::ReinforcementBatch>(shared.get());
  for (int reader : readers_of_[static_cast<int>(topic)]) {
    if (reader == node || !endpoints_[reader].up || !matched(node, reader)) continue;
    const int partition = endpoints_[reader].partition;
    if (batch != nullptr && partition >= 0 && batch->partition() != static_cast<std::uint32_t>(partition)) continue;
    send(node, reader, writer, serial, shared, now, 0);
  }
}

void Network::send(int from, int to, WriterId writer, std::uint64_t serial,
                   const std::shared_ptr<const Payload>& payload, Time now, std::uint8_t flags) {
  const TopicQos& qos = QosOf(TopicOfWriter(writer));
  const int a = endpoints_[from].host;
  const int b = endpoints_[to].host;
  Time at = now + latency(a, b) + rng_.between(Time(0), model_.jitter);
  if (rng_.chance(model_.spike)) {
    at += rng_.between(Time(0), model_.spike_max);
    ++counts_.delayed;
  }
  if (partitioned(a, b, now)) {
    if (!qos.reliable) {
      ++counts_.dropped;
      return;
    }
    at = std::max(at, partitioned_until_[a * num_hosts_ + b] + kRepairDelay + latency(a, b));
    flags |= kRepaired;
  }
  if (rng_.chance(model_.loss) || (loss_rule_ && loss_rule_(from, to, *payload))) {
    if (!qos.reliable) {
      ++counts_.dropped;
      return;
    }
    at += kRepairDelay * static_cast<std::int64_t>(1 + rng_.below(3));
    flags |= kRepaired;
    ++counts_.retransmitted;
  }
  // A reorder fault holds one sample back: a best-effort one may fall behind
  // later ones of its own stream, a reliable one holds its stream back.
  if (rng_.chance(model_.reorder)) at += rng_.between(Time(0), model_.reorder_max);
  Time& last = stream_last_[StreamKey(writer, to)];
  if (qos.reliable) {
    at = std::max(at, last);  // in write order
    last = at;
  } else {
    last = std::max(last, at);
  }
  // Reordered: the reader gets it before a sample of the topic sent to it earlier.
  Time& topic_last = reader_topic_last_[static_cast<std::size_t>(to) * protocol::kNumTopics +
                                        static_cast<std::size_t>(TopicOfWriter(writer))];
  if (at < topic_last) ++counts_.reordered;
  topic_last = std::max(topic_last, at);
  Event delivery;
  delivery.at = at;
  delivery.kind = EventKind::kDeliver;
  delivery.flags = flags;
  delivery.node = static_cast<std::uint32_t>(to);
  delivery.incarnation = endpoints_[to].incarnation;
  delivery.number = serial;
  delivery.writer = writer;
  delivery.payload = payload;
  if (rng_.chance(model_.duplicate)) {
    ++counts_.duplicated;
    Event copy = delivery;
    copy.flags |= kDuplicate;
    if (!qos.reliable) copy.at += rng_.between(Time(0), model_.reorder_max);
    queue_.push(std::move(delivery));
    queue_.push(std::move(copy));
    return;
  }
  queue_.push(std::move(delivery));
}

bool Network::admit(const Event& event) {
  const Endpoint& to = endpoints_[event.node];
  if (!to.up || to.incarnation != event.incarnation) return false;  // the reader died meanwhile
  if (!(event.flags & kRepaired)) return true;
  const std::uint32_t from = NodeOfWriter(event.writer);
  const Endpoint& writer = endpoints_[from];
  if (!writer.up || writer.incarnation != IncarnationOfWriter(event.writer)) {
    ++counts_.dropped;  // the writer died before it could repair the sample
    return false;
  }
  const TopicQos& qos = QosOf(TopicOfWriter(event.writer));
  if (qos.keep_all) return true;
  const std::uint64_t instance = qos.keyed ? InstanceOf(*event.payload) : 0;
  const auto it = serials_.find({event.writer, instance});
  if (it != serials_.end() && it->second - event.number >= static_cast<std::uint64_t>(qos.depth)) {
    ++counts_.dropped;  // keep-last: the writer's history no longer holds it
    return false;
  }
  return true;
}

bool Network::match(const Event& event, Time now) {
  const int a = static_cast<int>(event.node);
  const int b = static_cast<int>(event.other);
  if (!endpoints_[a].up || !endpoints_[b].up || endpoints_[a].incarnation != event.incarnation ||
      endpoints_[b].incarnation != event.other_incarnation) {
    return false;
  }
  set_matched(a, b, true);
  replay(a, b, now);
  replay(b, a, now);
  return true;
}

void Network::replay(int from, int to, Time now) {
  const Endpoint& e = endpoints_[from];
  for (int t = 0; t < protocol::kNumTopics; ++t) {
    if (!Has(endpoints_[to].reads, static_cast<Topic>(t))) continue;
    const auto it = histories_.find(WriterOf(static_cast<std::uint32_t>(from), e.incarnation, static_cast<Topic>(t)));
    if (it == histories_.end()) continue;
    for (const auto& [instance, kept] : it->second.instances) {
      for (const Retained& r : kept) send(from, to, it->first, r.serial, r.payload, now, kReplayed);
    }
  }
}

int Network::matched_writers(int reader, Topic topic) const {
  int n = 0;
  for (int w = 0; w < static_cast<int>(endpoints_.size()); ++w) {
    n += w != reader && endpoints_[w].up && Has(endpoints_[w].writes, topic) && matched(w, reader) ? 1 : 0;
  }
  return n;
}

std::vector<std::string> Network::instances_gone(const Event& event, Time now) const {
  std::vector<std::string> gone;
  const Endpoint& reader = endpoints_[event.node];
  if (!reader.up || reader.incarnation != event.incarnation) return gone;
  const auto held = leased_.find(event.writer);
  if (held == leased_.end()) return gone;
  const Endpoint& writer = endpoints_[event.other];
  const bool writer_alive = writer.up && writer.incarnation == IncarnationOfWriter(event.writer);
  if (event.flags & kPartitionLasted) {
    if (!writer_alive || !partitioned(reader.host, writer.host, now)) return gone;
  } else if (writer_alive) {
    return gone;
  }
  const Topic topic = TopicOfWriter(event.writer);
  for (const LeaseInstance& instance : held->second) {
    // Another live, matched writer of the same instance keeps it alive.
    bool kept = false;
    for (const auto& [other, instances] : leased_) {
      if (other == event.writer || TopicOfWriter(other) != topic) continue;
      const std::uint32_t n = NodeOfWriter(other);
      const Endpoint& e = endpoints_[n];
      if (!e.up || e.incarnation != IncarnationOfWriter(other) || !matched(static_cast<int>(n), event.node)) continue;
      for (const LeaseInstance& i : instances) kept |= i.instance == instance.instance;
    }
    if (!kept) gone.push_back(instance.key);
  }
  return gone;
}

}  // namespace lamas::sim
