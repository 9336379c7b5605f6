// File: sim_time.hpp
// Simulated time. The simulator keeps one true time (nanoseconds since the
// schedule began); each node reads it through its own NodeClock, with an
// offset and a drift, so roles never see a shared clock (design section 2:
// "time is injected").
//
//   NodeClock clock{.offset = Ms(-250), .drift_ppm = 80};
//   const Time local = clock.local(true_now);
//   const Time wake = clock.true_time_of(role.next_timer());
#pragma once

#include <chrono>
#include <cmath>

#include "common/protocol/role.hpp"

namespace lamas::sim {

using protocol::kNever;
using protocol::Time;

constexpr Time Us(std::int64_t us) { return std::chrono::microseconds(us); }
constexpr Time Ms(std::int64_t ms) { return std::chrono::milliseconds(ms); }
constexpr Time Sec(std::int64_t s) { return std::chrono::seconds(s); }
inline double Seconds(Time t) { return std::chrono::duration<double>(t).count(); }

// A node's clock: local = offset + true * (1 + drift_ppm / 1e6). Strictly
// increasing for |drift_ppm| < 1e6.
struct NodeClock {
  Time offset{0};
  double drift_ppm = 0.0;

  Time local(Time true_now) const {
    if (drift_ppm == 0.0) return offset + true_now;
    return offset + true_now + Time(static_cast<std::int64_t>(std::llround(
                                   static_cast<double>(true_now.count()) * drift_ppm * 1e-6)));
  }
  // The first true time at which local() >= `local_time` (kNever stays kNever).
  Time true_time_of(Time local_time) const {
    if (local_time == kNever) return kNever;
    const double scale = 1.0 + drift_ppm * 1e-6;
    Time t(static_cast<std::int64_t>(static_cast<double>((local_time - offset).count()) / scale));
    while (local(t) < local_time) t += Time(1 + (local_time - local(t)).count() / 2);
    while (t > Time(0) && local(t - Time(1)) >= local_time) t -= Time(1);
    return t;
  }
};

}  // namespace lamas::sim
