// File: waitset_loop.hpp
// The one blocking point of a service (style anchor 11): a WaitSet over the
// DATA_AVAILABLE conditions of its readers plus a GuardCondition for shutdown.
// No listener threads run service code; stop() (from a SignalStop thread or a
// test) wakes wait() at once, and every later wait() returns stopped.
//
//   lamas::dds::WaitSetLoop loop;
//   loop.attach(batches);
//   lamas::dds::SignalStop signals([&] { loop.stop(); });
//   for (;;) {
//     const auto ready = loop.wait(std::chrono::milliseconds(100));
//     if (ready.stopped) break;
//     if (ready.contains(batches)) Apply(batches.take());
//   }
#pragma once

#include <atomic>
#include <chrono>
#include <vector>

#include <fastdds/dds/core/condition/GuardCondition.hpp>
#include <fastdds/dds/core/condition/WaitSet.hpp>

#include "common/dds/reader.hpp"

namespace lamas::dds {

struct ReadySet {
  bool stopped = false;
  std::vector<const eprosima::fastdds::dds::DataReader*> readers;  // those with data

  bool contains(const ReaderBase& reader) const;
  bool empty() const { return readers.empty(); }
};

class WaitSetLoop {
 public:
  WaitSetLoop();
  ~WaitSetLoop();
  WaitSetLoop(const WaitSetLoop&) = delete;
  WaitSetLoop& operator=(const WaitSetLoop&) = delete;

  // A reader destroyed while attached detaches itself (Fast DDS conditions
  // leave their WaitSets on deletion), so destruction order is free.
  void attach(const ReaderBase& reader);
  void detach(const ReaderBase& reader);

  // Blocks until an attached reader has data, stop() is called, or `timeout`
  // passes (then the set is empty and not stopped).
  ReadySet wait(std::chrono::nanoseconds timeout);

  // Thread-safe; not async-signal-safe (call it from a SignalStop callback).
  void stop();
  bool stopped() const { return stopped_.load(); }

 private:
  eprosima::fastdds::dds::WaitSet waitset_;
  eprosima::fastdds::dds::GuardCondition guard_;
  std::atomic<bool> stopped_{false};
};

}  // namespace lamas::dds
