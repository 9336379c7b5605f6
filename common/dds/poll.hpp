// File: poll.hpp
// Polls a condition that DDS exposes only as a status to query (e.g. the
// matched-endpoint count), for "wait until discovery is done" helpers.
//
//   bool matched = lamas::dds::PollUntil([&] { return Count() >= 2; }, std::chrono::seconds(5));
#pragma once

#include <chrono>
#include <thread>

namespace lamas::dds {

inline constexpr std::chrono::milliseconds kPollInterval{5};

// True as soon as `done()` is; false if it is still false after `timeout`.
template <class Predicate>
bool PollUntil(Predicate done, std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (!done()) {
    if (std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::sleep_for(kPollInterval);
  }
  return true;
}

}  // namespace lamas::dds
