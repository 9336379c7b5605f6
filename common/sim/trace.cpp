#include "common/sim/trace.hpp"

#include <cstdio>

namespace lamas::sim {

void Summarize(const protocol::Payload& payload, std::uint64_t& a, std::uint64_t& b) {
  a = b = 0;
  std::visit(
      [&](const auto& m) {
        using T = std::decay_t<decltype(m)>;
        if constexpr (std::is_same_v<T, wire::GameSpec>) {
          a = m.run_id();
        } else if constexpr (std::is_same_v<T, wire::Tick>) {
          a = m.step();
          b = m.episode();
        } else if constexpr (std::is_same_v<T, wire::AgentAction>) {
          a = m.step();
          b = m.agent();
        } else if constexpr (std::is_same_v<T, wire::Transition>) {
          a = m.step();
          b = m.episode();
        } else if constexpr (std::is_same_v<T, wire::ReinforcementBatch>) {
          a = m.step();
          b = m.batch();
        } else if constexpr (std::is_same_v<T, wire::AutomatonShard>) {
          a = m.version();
          b = m.shard();
        } else if constexpr (std::is_same_v<T, wire::StoreStats>) {
          a = m.version();
          b = m.applied();
        } else if constexpr (std::is_same_v<T, wire::WalkerHeartbeat>) {
          a = m.beat();
          b = m.assignment_epoch();
        } else if constexpr (std::is_same_v<T, wire::WalkerAssignment>) {
          a = m.epoch();
          b = m.dummy_states().size();
        } else if constexpr (std::is_same_v<T, wire::EpisodeReport>) {
          a = m.episode();
          b = m.steps();
        }
      },
      payload);
}

Trace::Trace(std::size_t tail, bool keep_all) : tail_(tail == 0 ? 1 : tail), keep_all_(keep_all) {
  if (!keep_all_) events_.reserve(tail_);
}

void Trace::add(const TraceEvent& event) {
  ++recorded_;
  if (keep_all_ || events_.size() < tail_) {
    events_.push_back(event);
    return;
  }
  events_[next_] = event;
  next_ = (next_ + 1) % tail_;
}

std::int32_t Trace::text(std::string line) {
  texts_.push_back(std::move(line));
  return static_cast<std::int32_t>(texts_.size() - 1);
}

std::vector<std::string> Trace::format(const std::vector<std::string>& node_names) const {
  std::vector<std::string> out;
  out.reserve(events_.size());
  const std::size_t n = events_.size();
  const std::size_t first = keep_all_ || n < tail_ ? 0 : next_;
  for (std::size_t i = 0; i < n; ++i) out.push_back(line(events_[(first + i) % n], node_names));
  return out;
}

std::string Trace::line(const TraceEvent& e, const std::vector<std::string>& names) const {
  const auto name = [&](std::uint32_t node) {
    return node < names.size() ? names[node] : "node" + std::to_string(node);
  };
  const char* topic = protocol::TopicName(e.topic);
  char head[64];
  std::snprintf(head, sizeof head, "%12.6f ", Seconds(e.at));
  std::string s = head + name(e.node) + "#" + std::to_string(e.incarnation) + " ";
  const std::string fields = " (" + std::to_string(e.a) + ", " + std::to_string(e.b) + ")";
  const std::string flags = std::string(e.flags & 1 ? " repaired" : "") + (e.flags & 2 ? " duplicate" : "") +
                            (e.flags & 4 ? " replayed" : "");
  const std::string text = e.text >= 0 ? texts_[static_cast<std::size_t>(e.text)] : "";
  switch (e.kind) {
    case TraceKind::kStart: return s + "starts";
    case TraceKind::kCrash: return s + "crashes" + (text.empty() ? "" : ": " + text);
    case TraceKind::kPublish: return s + "publishes " + topic + fields;
    case TraceKind::kDeliver: return s + "<- " + topic + fields + " from " + name(e.other) + flags;
    case TraceKind::kDrop: return s + "drops " + topic + fields + " from " + name(e.other) + flags;
    case TraceKind::kTimer: return s + "timer";
    case TraceKind::kMatched: return s + "matched with " + name(e.other);
    case TraceKind::kGone: return s + "<- instance gone: " + topic + " " + text;
    case TraceKind::kWriters: return s + "<- writers matched: " + topic + " " + std::to_string(e.a);
    case TraceKind::kLog: return s + "log: " + text;
    case TraceKind::kFault: return s + "FAULT " + text;
    case TraceKind::kFinished: return s + "finished";
    case TraceKind::kCheck: return s + "CHECK FAILED " + text;
  }
  return s;
}

}  // namespace lamas::sim
