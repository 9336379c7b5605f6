#include "common/sim/fault_counts.hpp"

#include <utility>

namespace lamas::sim {
namespace {

template <class F>
void ForEach(FaultCounts& c, F f) {
  f("delayed", c.delayed);
  f("dropped", c.dropped);
  f("retransmitted", c.retransmitted);
  f("duplicated", c.duplicated);
  f("reordered", c.reordered);
  f("partitions", c.partitions);
  f("crashes", c.crashes);
  f("power_losses", c.power_losses);
  f("restarts", c.restarts);
  f("joins", c.joins);
  f("leaves", c.leaves);
  f("rogue", c.rogue);
}

}  // namespace

FaultCounts& FaultCounts::operator+=(const FaultCounts& o) {
  FaultCounts other = o;
  std::uint64_t values[16];
  int i = 0;
  ForEach(other, [&](const char*, std::uint64_t& v) { values[i++] = v; });
  i = 0;
  ForEach(*this, [&](const char*, std::uint64_t& v) { v += values[i++]; });
  return *this;
}

std::uint64_t FaultCounts::total() const {
  FaultCounts copy = *this;
  std::uint64_t sum = 0;
  ForEach(copy, [&](const char*, std::uint64_t& v) { sum += v; });
  return sum;
}

std::string FaultCounts::json() const {
  FaultCounts copy = *this;
  std::string out = "{";
  ForEach(copy, [&](const char* name, std::uint64_t& v) {
    if (out.size() > 1) out += ",";
    out += "\"" + std::string(name) + "\":" + std::to_string(v);
  });
  return out + "}";
}

std::string FaultCounts::text() const {
  FaultCounts copy = *this;
  std::string out;
  ForEach(copy, [&](const char* name, std::uint64_t& v) {
    if (v == 0) return;
    if (!out.empty()) out += ", ";
    std::string kind = name;
    for (char& ch : kind) ch = ch == '_' ? ' ' : ch;
    out += std::to_string(v) + " " + kind;
  });
  return out.empty() ? "none" : out;
}

}  // namespace lamas::sim
