#include "common/sim/cluster.hpp"

#include <algorithm>

#include "common/core/error.hpp"

namespace lamas::sim {

using protocol::Delivery;
using protocol::Input;
using protocol::Outbox;

Cluster::Cluster(std::uint64_t seed, LinkModel model, ClusterHooks& hooks, Trace& trace)
    : hooks_(hooks), trace_(trace), network_(queue_, SimRng(seed), model, counts_) {}

int Cluster::add_node(NodeSpec spec) {
  const int id = network_.add_endpoint(spec.host, spec.reads, spec.writes, spec.partition);
  Node node;
  node.clock = spec.clock;
  node.announced.assign(protocol::kNumTopics, -1);
  names_.push_back(spec.name);
  node.spec = std::move(spec);
  nodes_.push_back(std::move(node));
  return id;
}

void Cluster::boot(int node, Time at) {
  Event start;
  start.at = std::max(at, now_);
  start.kind = EventKind::kStart;
  start.node = static_cast<std::uint32_t>(node);
  queue_.push(std::move(start));
}

void Cluster::crash(int id, const std::string& why) {
  Node& node = nodes_[id];
  if (node.state != State::kUp) return;
  trace_.add({.at = now_, .kind = TraceKind::kCrash, .node = static_cast<std::uint32_t>(id),
              .incarnation = node.incarnation, .text = why.empty() ? -1 : trace_.text(why)});
  node.role.reset();
  node.state = State::kDown;
  node.timer_at = kNever;
  ++node.timer_gen;
  node.busy_until = Time(0);
  node.waiting.clear();
  node.last_of.clear();
  node.wake_pending = false;  // a wake still queued is of this incarnation: ignored
  network_.down(id, now_);
}

void Cluster::retire(int id) {
  crash(id, "retired");
  nodes_[id].state = State::kRetired;
}

void Cluster::at(Time when, std::function<void()> action) {
  controls_.push_back(std::move(action));
  Event control;
  control.at = std::max(when, now_);
  control.kind = EventKind::kControl;
  control.number = controls_.size() - 1;
  queue_.push(std::move(control));
}

void Cluster::run(Time limit) {
  stopped_ = false;
  while (!stopped_ && !queue_.empty() && queue_.top().at <= limit) {
    Event event = queue_.pop();
    now_ = event.at;
    ++events_;
    dispatch(event);
  }
}

void Cluster::dispatch(Event& event) {
  switch (event.kind) {
    case EventKind::kStart: return on_start(event);
    case EventKind::kDeliver: return on_deliver(event);
    case EventKind::kTimer: return on_timer(event);
    case EventKind::kMatch: return on_match(event);
    case EventKind::kLivelinessLost: return on_liveliness(event);
    case EventKind::kWake: return on_wake(event);
    case EventKind::kControl: {
      // Moved out first: the action may schedule more actions.
      std::function<void()> action = std::move(controls_[event.number]);
      action();
      return;
    }
  }
}

void Cluster::on_start(const Event& event) {
  const int id = static_cast<int>(event.node);
  Node& node = nodes_[id];
  if (node.state == State::kUp || node.state == State::kRetired) return;
  node.incarnation = ++node.incarnations;
  node.role = node.spec.make(node.incarnation);
  node.state = State::kUp;
  node.announced.assign(protocol::kNumTopics, -1);
  network_.up(id, node.incarnation, now_);
  trace_.add({.at = now_, .kind = TraceKind::kStart, .node = event.node, .incarnation = node.incarnation});
  hooks_.on_booted(id);
  if (node.state != State::kUp) return;
  call(id, nullptr, [&](protocol::Role& role, Time local, Outbox& out) {
    role.start(local, out);
  });
}

void Cluster::on_deliver(Event& event) {
  const int id = static_cast<int>(event.node);
  Node& node = nodes_[id];
  if (node.state != State::kUp || node.incarnation != event.incarnation) return;
  if (now_ < node.busy_until || !node.waiting.empty()) {  // busy: the sample waits in its reader
    const Topic topic = protocol::TopicOf(*event.payload);
    const TopicQos& qos = QosOf(topic);
    if (!qos.keep_all && qos.depth == 1) {
      const std::pair<int, std::uint64_t> key{static_cast<int>(topic), InstanceOf(*event.payload)};
      if (const auto held = node.last_of.find(key); held != node.last_of.end()) node.waiting.erase(held->second);
      node.waiting.push_back(std::move(event));
      node.last_of[key] = std::prev(node.waiting.end());
    } else {
      node.waiting.push_back(std::move(event));
    }
    wake_at(id, node.busy_until);
    return;
  }
  deliver(id, event);
}

void Cluster::wake_at(int id, Time at) {
  Node& node = nodes_[id];
  if (node.wake_pending) return;
  node.wake_pending = true;
  Event wake;
  wake.at = std::max(at, now_);
  wake.kind = EventKind::kWake;
  wake.node = static_cast<std::uint32_t>(id);
  wake.incarnation = node.incarnation;
  queue_.push(std::move(wake));
}

void Cluster::on_wake(const Event& event) {
  const int id = static_cast<int>(event.node);
  Node& node = nodes_[id];
  if (node.state != State::kUp || node.incarnation != event.incarnation || !node.wake_pending) return;
  node.wake_pending = false;
  if (now_ < node.busy_until) return wake_at(id, node.busy_until);
  if (node.waiting.empty()) return;
  Event next = std::move(node.waiting.front());
  node.waiting.pop_front();
  const Topic topic = protocol::TopicOf(*next.payload);
  if (const TopicQos& qos = QosOf(topic); !qos.keep_all && qos.depth == 1) {
    node.last_of.erase({static_cast<int>(topic), InstanceOf(*next.payload)});
  }
  deliver(id, next);
  if (node.state == State::kUp && !node.waiting.empty()) wake_at(id, node.busy_until);
}

void Cluster::deliver(int id, Event& event) {
  std::uint64_t a = 0, b = 0;
  Summarize(*event.payload, a, b);
  const Topic topic = protocol::TopicOf(*event.payload);
  if (!network_.admit(event)) {
    trace_.add({.at = now_, .kind = TraceKind::kDrop, .topic = topic, .flags = event.flags, .node = event.node,
                .incarnation = event.incarnation, .other = NodeOfWriter(event.writer), .a = a, .b = b});
    return;
  }
  trace_.add({.at = now_, .kind = TraceKind::kDeliver, .topic = topic, .flags = event.flags, .node = event.node,
              .incarnation = event.incarnation, .other = NodeOfWriter(event.writer), .a = a, .b = b});
  const Delivery delivery{event.payload.get(), event.writer};
  call(id, &delivery, [&](protocol::Role& role, Time local, Outbox& out) {
    role.on_input(local, Input(delivery), out);
  });
}

void Cluster::on_timer(const Event& event) {
  const int id = static_cast<int>(event.node);
  Node& node = nodes_[id];
  if (node.state != State::kUp || event.number != node.timer_gen) return;
  node.timer_at = kNever;
  if (now_ < node.busy_until) {
    node.timer_at = node.busy_until;
    Event later = event;
    later.at = node.busy_until;
    queue_.push(std::move(later));
    return;
  }
  if (node.clock.local(now_) < node.role->next_timer()) return schedule_timer(id);
  call(id, nullptr, [&](protocol::Role& role, Time local, Outbox& out) {
    role.on_timer(local, out);
  });
}

void Cluster::on_match(const Event& event) {
  if (!network_.match(event, now_)) return;
  trace_.add({.at = now_, .kind = TraceKind::kMatched, .node = event.node, .incarnation = event.incarnation,
              .other = event.other});
  announce_writers(static_cast<int>(event.node));
  announce_writers(static_cast<int>(event.other));
}

void Cluster::on_liveliness(const Event& event) {
  const int id = static_cast<int>(event.node);
  if (nodes_[id].state != State::kUp || nodes_[id].incarnation != event.incarnation) return;
  const Topic topic = TopicOfWriter(event.writer);
  for (std::string& key : network_.instances_gone(event, now_)) {
    trace_.add({.at = now_, .kind = TraceKind::kGone, .topic = topic, .node = event.node,
                .incarnation = event.incarnation, .other = event.other, .text = trace_.text(key)});
    input(id, protocol::InstanceGone{topic, std::move(key)});
    if (nodes_[id].state != State::kUp) return;
  }
  announce_writers(id);
}

void Cluster::announce_writers(int reader) {
  Node& node = nodes_[reader];
  for (Topic topic : kAnnouncedTopics) {
    if (node.state != State::kUp || !Has(node.spec.reads, topic)) continue;
    const int n = network_.matched_writers(reader, topic);
    int& last = node.announced[static_cast<int>(topic)];
    if (n == last) continue;
    last = n;
    trace_.add({.at = now_, .kind = TraceKind::kWriters, .topic = topic, .node = static_cast<std::uint32_t>(reader),
                .incarnation = node.incarnation, .a = static_cast<std::uint64_t>(n)});
    input(reader, protocol::WritersMatched{topic, n});
  }
}

void Cluster::input(int node, const Input& in) {
  call(node, nullptr, [&](protocol::Role& role, Time local, Outbox& out) {
    role.on_input(local, in, out);
  });
}

template <class Call>
void Cluster::call(int id, const Delivery* delivery, Call&& invoke) {
  Node& node = nodes_[id];
  const std::uint32_t incarnation = node.incarnation;
  out_.effects.clear();
  try {
    invoke(*node.role, node.clock.local(now_), out_);
  } catch (const RuntimeFailure& e) {
    out_.effects.clear();
    return hooks_.on_role_error(id, RoleError::kRuntimeFailure, e.what());
  } catch (const UsageError& e) {
    out_.effects.clear();
    return hooks_.on_role_error(id, RoleError::kUsageError, e.what());
  } catch (const std::exception& e) {
    out_.effects.clear();
    return hooks_.on_role_error(id, RoleError::kInternal, e.what());
  }
  hooks_.inspect(id, delivery, out_);
  const Time cost = node.spec.cost ? node.spec.cost(delivery, out_) : Time(0);
  node.busy_total += cost;
  const Time sent = now_ + cost;
  node.busy_until = sent;
  for (protocol::Effect& effect : out_.effects) {
    if (node.state != State::kUp || node.incarnation != incarnation) break;  // a hook crashed it
    if (auto* payload = std::get_if<Payload>(&effect)) {
      std::uint64_t a = 0, b = 0;
      Summarize(*payload, a, b);
      trace_.add({.at = now_, .kind = TraceKind::kPublish, .topic = protocol::TopicOf(*payload),
                  .node = static_cast<std::uint32_t>(id), .incarnation = incarnation, .a = a, .b = b});
      network_.publish(id, std::move(*payload), sent);
    } else {
      if (const auto* log = std::get_if<protocol::LogLine>(&effect)) {
        trace_.add({.at = now_, .kind = TraceKind::kLog, .node = static_cast<std::uint32_t>(id),
                    .incarnation = incarnation, .text = trace_.text(log->text)});
      }
      hooks_.on_effect(id, effect);
    }
  }
  out_.effects.clear();
  if (node.state != State::kUp || node.incarnation != incarnation) return;
  if (node.role->finished()) {
    node.state = State::kDone;
    ++node.timer_gen;
    node.timer_at = kNever;
    trace_.add({.at = now_, .kind = TraceKind::kFinished, .node = static_cast<std::uint32_t>(id),
                .incarnation = incarnation});
    hooks_.on_finished(id);
    return;
  }
  schedule_timer(id);
}

void Cluster::schedule_timer(int id) {
  Node& node = nodes_[id];
  const Time wanted = node.role->next_timer();
  if (wanted == kNever) {
    node.timer_at = kNever;
    ++node.timer_gen;
    return;
  }
  Time at = node.clock.true_time_of(wanted);
  at = std::max(at, std::max(node.busy_until, now_ + (at <= now_ ? node.spec.min_timer_gap : Time(0))));
  if (node.timer_at != kNever && node.timer_at <= at) return;  // the pending one fires first and looks again
  node.timer_at = at;
  Event timer;
  timer.at = at;
  timer.kind = EventKind::kTimer;
  timer.node = static_cast<std::uint32_t>(id);
  timer.incarnation = node.incarnation;
  timer.number = ++node.timer_gen;
  queue_.push(std::move(timer));
}

}  // namespace lamas::sim
