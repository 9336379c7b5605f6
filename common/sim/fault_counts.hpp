// File: fault_counts.hpp
// What a schedule did to the run, by kind (the `faults` object of
// `lamas simulate --json`).
#pragma once

#include <cstdint>
#include <string>

namespace lamas::sim {

struct FaultCounts {
  std::uint64_t delayed = 0;      // a sample held back by a latency spike
  std::uint64_t dropped = 0;      // lost for good: best-effort loss, a partition, keep-last overwrite
  std::uint64_t retransmitted = 0;  // reliable loss repaired after a heartbeat period
  std::uint64_t duplicated = 0;
  std::uint64_t reordered = 0;    // delivered before a sample written earlier on the same stream
  std::uint64_t partitions = 0;
  std::uint64_t crashes = 0;
  std::uint64_t power_losses = 0; // host power lost: unsynced writes gone
  std::uint64_t restarts = 0;
  std::uint64_t joins = 0;
  std::uint64_t leaves = 0;
  std::uint64_t rogue = 0;        // samples of another run sent by the rogue node

  FaultCounts& operator+=(const FaultCounts& o);
  std::uint64_t total() const;
  // {"delayed":1,...} in the order above.
  std::string json() const;
  // "500 delayed, 143 dropped, ..." (kinds that happened, in the order above;
  // "none" when nothing did), for people.
  std::string text() const;
};

}  // namespace lamas::sim
