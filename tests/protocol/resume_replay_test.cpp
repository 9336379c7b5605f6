// ReplayNashJudgement (resume_replay.hpp): a resumed lockstep referee re-derives
// the Nash-path verdicts of the episodes before the interruption exactly, and
// refuses a record the replay does not reproduce.
#include "common/protocol/resume_replay.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "common/algorithms/la_learner.hpp"
#include "common/eval/nash_path.hpp"
#include "common/games/registry.hpp"

namespace lamas::protocol {
namespace {

struct Played {
  std::vector<EpisodeMetrics> episodes;
  std::vector<std::uint8_t> nash;
};

// The uninterrupted run's episodes and its verdict after each (the referee's rule).
Played PlayInProcess(const RunSpec& spec, int episodes) {
  LaLearner learner(spec.game, spec.config, spec.variant, spec.seed, /*run=*/0);
  Played played;
  for (int e = 0; e < episodes; ++e) {
    played.episodes.push_back(learner.run_episode(e));
    played.nash.push_back(FollowsNashPath(*spec.game, learner.greedy_policy()) ? 1 : 0);
  }
  return played;
}

RunSpec Gg1Spec() {
  RunConfig config;
  config.episodes = 200;
  return MakeRunSpec(LoadGame("gg1"), config, /*seed=*/1, RunMode::kLockstep, /*run_id=*/7);
}

TEST(ResumeReplay, TheReplayedVerdictsAreTheUninterruptedRunsOnesOnAndOffTheNashPath) {
  const RunSpec spec = Gg1Spec();
  const Played played = PlayInProcess(spec, 80);
  // GG1, seed 1: on and off the Nash path within 80 episodes (so both verdicts are checked).
  ASSERT_GT(std::count(played.nash.begin(), played.nash.end(), 0), 0);
  ASSERT_GT(std::count(played.nash.begin(), played.nash.end(), 1), 0);
  const auto replayed = ReplayNashJudgement(spec, played.episodes);
  ASSERT_TRUE(replayed.has_value());
  EXPECT_EQ(*replayed, played.nash);
}

TEST(ResumeReplay, ARecordTheReplayDoesNotReproduceGivesNoVerdicts) {
  const RunSpec spec = Gg1Spec();
  Played played = PlayInProcess(spec, 10);
  played.episodes[6].collisions += 1;
  EXPECT_FALSE(ReplayNashJudgement(spec, played.episodes).has_value());
  played = PlayInProcess(spec, 10);
  played.episodes[3].general_entropy = std::nextafter(played.episodes[3].general_entropy, 9.0);
  EXPECT_FALSE(ReplayNashJudgement(spec, played.episodes).has_value());
}

TEST(ResumeReplay, NoRecordedEpisodesGiveNoVerdictsToReplay) {
  const auto replayed = ReplayNashJudgement(Gg1Spec(), {});
  ASSERT_TRUE(replayed.has_value());
  EXPECT_TRUE(replayed->empty());
}

}  // namespace
}  // namespace lamas::protocol
