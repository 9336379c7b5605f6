#include "common/experiments/resource_usage.hpp"

#include <sys/resource.h>

namespace lamas {

std::int64_t PeakRssBytes() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<std::int64_t>(usage.ru_maxrss) * 1024;
}

}  // namespace lamas
