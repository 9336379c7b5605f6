// File: event_queue.hpp
// The simulator's one queue of things that will happen, ordered by (true time,
// sequence number): two events at the same time run in the order they were
// scheduled, so a schedule is a pure function of its seed and replays exactly.
//
//   EventQueue queue;
//   queue.push(Event{.at = Ms(5), .kind = EventKind::kTimer, .node = 3});
//   while (!queue.empty()) Dispatch(queue.pop());
#pragma once

#include <cstdint>
#include <memory>
#include <queue>
#include <vector>

#include "common/protocol/role.hpp"
#include "common/sim/sim_time.hpp"

namespace lamas::sim {

enum class EventKind : std::uint8_t {
  kStart,            // boot incarnation `incarnation` of `node`
  kDeliver,          // `payload` from `writer` reaches `node`
  kTimer,            // `node`'s timer (generation `number`)
  kMatch,            // discovery between `node` and `other` is complete
  kLivelinessLost,   // `node` notices that writer `writer` (of node `other`) is gone
  kControl,          // a scheduled action of the fault plan or the runner (`number`)
  kWake,             // busy `node` is free: it takes the next sample waiting for it
};

// Sample flags.
inline constexpr std::uint8_t kRepaired = 1;    // lost once, repaired by the reliable protocol
inline constexpr std::uint8_t kDuplicate = 2;   // an injected second copy
inline constexpr std::uint8_t kReplayed = 4;    // durable history sent to a late joiner

struct Event {
  Time at{0};
  std::uint64_t seq = 0;  // set by push
  EventKind kind = EventKind::kControl;
  std::uint8_t flags = 0;
  std::uint32_t node = 0;
  std::uint32_t incarnation = 0;  // of `node` when scheduled; a later one ignores it
  std::uint32_t other = 0;
  std::uint32_t other_incarnation = 0;
  std::uint64_t number = 0;       // timer generation, sample serial, control index
  protocol::WriterId writer = 0;
  std::shared_ptr<const protocol::Payload> payload;  // shared by every recipient
};

class EventQueue {
 public:
  void push(Event event) {
    event.seq = next_seq_++;
    heap_.push(std::move(event));
  }
  bool empty() const { return heap_.empty(); }
  std::size_t size() const { return heap_.size(); }
  const Event& top() const { return heap_.top(); }
  Event pop() {
    Event event = std::move(const_cast<Event&>(heap_.top()));
    heap_.pop();
    return event;
  }
  std::uint64_t pushed() const { return next_seq_; }

 private:
  struct Later {
    bool operator()(const Event& a, const Event& b) const {
      return a.at != b.at ? a.at > b.at : a.seq > b.seq;
    }
  };
  std::priority_queue<Event, std::vector<Event>, Later> heap_;
  std::uint64_t next_seq_ = 0;
};

}  // namespace lamas::sim
