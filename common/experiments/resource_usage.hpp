// File: resource_usage.hpp
// Peak resident memory of this process and a monotonic wall clock, for the
// figures every command reports.
#pragma once

#include <chrono>
#include <cstdint>

namespace lamas {

// Peak resident set size in bytes (getrusage ru_maxrss).
std::int64_t PeakRssBytes();

class Stopwatch {
 public:
  Stopwatch() : start_(std::chrono::steady_clock::now()) {}
  double seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  std::chrono::steady_clock::time_point start_;
};

}  // namespace lamas
