// File: hop_trace.hpp
// An opt-in trace of one process's hops (docs/dds-figures.md, the hop chain
// of a lockstep step): with LAMAS_HOP_TRACE=DIR set, RoleHost records each
// wake-up of its loop, each sample it hands to the role and each sample it
// writes, with CLOCK_MONOTONIC nanoseconds (comparable across the processes
// of one host), and writes them to DIR/<pid>.tsv when it ends. Lines:
//   <ns> <event> <topic> <step>   event: wake | take | send | write |
//                                          checkpoint | checkpointed | arrive
// (send: a write begins; write: it returned; arrive: DDS's receive thread
// had the first sample of a take; checkpoint(ed): the handler's call)
// Recording is a push into a preallocated buffer, so a trace run is timed as
// it runs; scripts/hop_chain.py turns the files into the step's hop chain.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "common/protocol/role.hpp"

namespace lamas::net {

class HopTrace {
 public:
  enum class Event : std::uint8_t { kWake, kTake, kSend, kWrite, kCheckpoint, kCheckpointDone, kArrive };

  // CLOCK_MONOTONIC in nanoseconds.
  static std::int64_t Now();

  // Enabled by LAMAS_HOP_TRACE; otherwise every call is a test of a flag.
  static HopTrace FromEnvironment(std::string role);
  ~HopTrace();
  HopTrace(HopTrace&&) noexcept;
  HopTrace& operator=(HopTrace&&) = delete;

  bool enabled() const { return !dir_.empty(); }
  void mark(Event event) {
    if (enabled()) record(event, -1, 0, 0);
  }
  // `at`: when it happened, if not now (kArrive: on DDS's receive thread).
  // A Transition carrying the next Tick is also that Tick's event, at the same time.
  void note(Event event, const protocol::Payload& payload, std::int64_t at = 0) {
    if (!enabled()) return;
    if (at == 0) at = Now();
    record(event, static_cast<int>(protocol::TopicOf(payload)), StepOf(payload), at);
    const auto* transition = std::get_if<wire::Transition>(&payload);
    if (transition != nullptr && !transition->next_tick().empty()) {
      record(event, static_cast<int>(protocol::Topic::kTick),
             transition->next_tick().front().step(), at);
    }
  }

 private:
  struct Entry {
    std::int64_t ns;
    Event event;
    int topic;
    std::uint64_t step;
  };
  HopTrace(std::string dir, std::string role);
  static std::uint64_t StepOf(const protocol::Payload& payload);
  void record(Event event, int topic, std::uint64_t step, std::int64_t at);

  std::string dir_;
  std::string role_;
  std::vector<Entry> entries_;
};

}  // namespace lamas::net
