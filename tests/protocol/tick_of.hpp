// File: tick_of.hpp
// The protocol tests' Tick: step `step` of run `spec` beginning in `state`, as
// the referee announces it (episode fields 0 unless the test sets them).
#pragma once

#include <cstdint>

#include "common/protocol/run_spec.hpp"
#include "lamas_wire.h"

namespace lamas::protocol {

inline wire::Tick TickOf(const RunSpec& spec, std::uint64_t step, StateId state,
                         bool dummies_act = true) {
  wire::Tick tick;
  tick.run_id(spec.run_id);
  tick.step(step);
  tick.old_state(state);
  tick.dummies_act(dummies_act);
  return tick;
}

}  // namespace lamas::protocol
