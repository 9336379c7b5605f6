// File: trace.hpp
// What happened in a schedule, compactly: every start, crash, publication,
// delivery, timer and fault as a fixed-size record (no text is formatted
// while the schedule runs). A failure report prints the last N; `--trace`
// keeps and prints them all.
//
//   Trace trace(/*tail=*/40, /*keep_all=*/false);
//   trace.add({.at = now, .kind = TraceKind::kDeliver, .node = 3, ...});
//   for (const std::string& line : trace.format(names)) std::cerr << line << "\n";
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "common/protocol/role.hpp"
#include "common/sim/sim_time.hpp"

namespace lamas::sim {

enum class TraceKind : std::uint8_t {
  kStart, kCrash, kPublish, kDeliver, kDrop, kTimer, kMatched, kGone, kWriters, kLog, kFault, kFinished, kCheck,
};

struct TraceEvent {
  Time at{0};
  TraceKind kind = TraceKind::kFault;
  protocol::Topic topic = protocol::Topic::kGameSpec;
  std::uint8_t flags = 0;
  std::uint32_t node = 0;
  std::uint32_t incarnation = 0;
  std::uint32_t other = 0;    // the writer's node (deliveries), the other node (matches)
  std::uint64_t a = 0;        // topic fields: step / version / epoch / episode ...
  std::uint64_t b = 0;
  std::int32_t text = -1;     // index of a text (logs, faults, checks)
};

// Two numbers that identify a sample in a trace line (e.g. a tick's step, a
// shard's number and version).
void Summarize(const protocol::Payload& payload, std::uint64_t& a, std::uint64_t& b);

class Trace {
 public:
  Trace(std::size_t tail, bool keep_all);

  void add(const TraceEvent& event);
  std::int32_t text(std::string line);
  // The kept events (the last `tail`, or all), one line each.
  std::vector<std::string> format(const std::vector<std::string>& node_names) const;
  std::uint64_t recorded() const { return recorded_; }

 private:
  std::string line(const TraceEvent& e, const std::vector<std::string>& names) const;

  std::size_t tail_;
  bool keep_all_;
  std::vector<TraceEvent> events_;
  std::size_t next_ = 0;  // ring position when !keep_all_
  std::uint64_t recorded_ = 0;
  std::vector<std::string> texts_;
};

}  // namespace lamas::sim
