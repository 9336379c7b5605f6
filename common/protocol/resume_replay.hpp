// File: resume_replay.hpp
// A lockstep run is a function of its seed (design section 2): `lamas train
// --runs 1` plays the same episodes on the same tables. A resumed referee has
// the finished episodes' metrics from the store's checkpoint, but not the
// Nash-path judgement the interrupted referee made after each of them. It
// replays those episodes in process and judges each one's final table, as the
// uninterrupted referee did. The replay must reproduce every recorded episode
// exactly (steps, rewards, collisions, entropies, updates), which also checks
// the run against its checkpoint; if one differs, nothing is returned.
//
//   if (auto nash = ReplayNashJudgement(spec, finished)) nash_ = *nash;
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "common/algorithms/learner.hpp"
#include "common/protocol/run_spec.hpp"

namespace lamas::protocol {

// One verdict (1: follows a Nash path) per recorded episode, or nullopt when
// the replay differs from the record at some episode.
std::optional<std::vector<std::uint8_t>> ReplayNashJudgement(const RunSpec& spec,
                                                             const std::vector<EpisodeMetrics>& recorded);

}  // namespace lamas::protocol
