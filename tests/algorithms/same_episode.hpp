// File: same_episode.hpp
// SameEpisode(a, b): whether two runs' episodes agree to the last bit in every
// metric of design S9, naming the first that differs. For the tests that compare
// two ways of running one configuration:
//   ASSERT_TRUE(SameEpisode(learner.run_episode(e), reference.run_episode())) << "episode " << e;
#pragma once

#include <gtest/gtest.h>

#include "common/algorithms/learner.hpp"

namespace lamas {

inline ::testing::AssertionResult SameEpisode(const EpisodeMetrics& a, const EpisodeMetrics& b) {
  if (a.steps != b.steps) return ::testing::AssertionFailure() << "steps " << a.steps << " vs " << b.steps;
  if (a.reward != b.reward) return ::testing::AssertionFailure() << "rewards differ";
  if (a.collisions != b.collisions) {
    return ::testing::AssertionFailure() << "collisions " << a.collisions << " vs " << b.collisions;
  }
  if (a.la_updates != b.la_updates) {
    return ::testing::AssertionFailure() << "la_updates " << a.la_updates << " vs " << b.la_updates;
  }
  if (a.start_entropy != b.start_entropy) {
    return ::testing::AssertionFailure() << "start_entropy " << a.start_entropy << " vs " << b.start_entropy;
  }
  if (a.general_entropy != b.general_entropy) {
    return ::testing::AssertionFailure() << "general_entropy " << a.general_entropy << " vs " << b.general_entropy;
  }
  return ::testing::AssertionSuccess();
}

}  // namespace lamas
