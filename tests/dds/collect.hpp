// File: collect.hpp
// Test helper: takes samples from a reader through a WaitSetLoop until a
// condition on everything received so far holds, or a generous deadline
// passes (then the test's own assertions report what was missing).
//
//   auto shards = Collect(reader, [](const auto& got) { return got.size() >= 50; });
#pragma once

#include <chrono>
#include <vector>

#include "common/dds/waitset_loop.hpp"

namespace lamas::dds::testing {

// Long enough for discovery plus reliable repair on a loaded 2-core box; a
// healthy run needs well under a second.
inline constexpr std::chrono::seconds kDeadline{20};

template <class T, class Done>
std::vector<T> Collect(Reader<T>& reader, Done done, std::chrono::milliseconds deadline = kDeadline) {
  WaitSetLoop loop;
  loop.attach(reader);
  std::vector<T> got;
  const auto end = std::chrono::steady_clock::now() + deadline;
  while (!done(got) && std::chrono::steady_clock::now() < end) {
    if (loop.wait(std::chrono::milliseconds(50)).contains(reader)) {
      for (T& sample : reader.take()) got.push_back(std::move(sample));
    }
  }
  return got;
}

}  // namespace lamas::dds::testing
