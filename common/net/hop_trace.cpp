#include "common/net/hop_trace.hpp"

#include <time.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>

namespace lamas::net {

HopTrace HopTrace::FromEnvironment(std::string role) {
  const char* dir = std::getenv("LAMAS_HOP_TRACE");
  return HopTrace(dir != nullptr ? dir : "", std::move(role));
}

HopTrace::HopTrace(std::string dir, std::string role) : dir_(std::move(dir)), role_(std::move(role)) {
  if (enabled()) entries_.reserve(1 << 20);
}

HopTrace::HopTrace(HopTrace&&) noexcept = default;

HopTrace::~HopTrace() {
  if (!enabled() || entries_.empty()) return;
  std::ofstream file(dir_ + "/" + std::to_string(::getpid()) + ".tsv");
  static constexpr const char* kEvents[] = {"wake", "take", "send", "write", "checkpoint", "checkpointed", "arrive"};
  file << "# " << role_ << "\n";
  for (const Entry& e : entries_) {
    file << e.ns << '\t' << kEvents[static_cast<int>(e.event)] << '\t'
         << (e.topic < 0 ? "-" : protocol::TopicName(static_cast<protocol::Topic>(e.topic))) << '\t' << e.step << '\n';
  }
}

std::uint64_t HopTrace::StepOf(const protocol::Payload& payload) {
  return std::visit(
      [](const auto& sample) -> std::uint64_t {
        if constexpr (requires { sample.step(); }) {
          return sample.step();
        } else if constexpr (requires { sample.version(); }) {
          return sample.version();
        } else {
          return 0;
        }
      },
      payload);
}

std::int64_t HopTrace::Now() {
  timespec now{};
  ::clock_gettime(CLOCK_MONOTONIC, &now);
  return static_cast<std::int64_t>(now.tv_sec) * 1000000000 + now.tv_nsec;
}

void HopTrace::record(Event event, int topic, std::uint64_t step, std::int64_t at) {
  entries_.push_back({at != 0 ? at : Now(), event, topic, step});
}

}  // namespace lamas::net
