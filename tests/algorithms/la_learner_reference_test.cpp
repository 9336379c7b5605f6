// LaLearner's step over the OutcomeCache against the public step functions the
// networked roles use (PlayActor with the game's sample, AppendReinforcements,
// ApplyUpdates with its eager entropy refresh), driven by hand through the same
// EpisodeDriver and DummyAgents: every table after every episode and every
// episode's metrics must be the same to the last bit.
#include <gtest/gtest.h>

#include "common/algorithms/la_learner.hpp"
#include "common/games/grid_games.hpp"
#include "common/games/scaling_games.hpp"
#include "tests/algorithms/same_episode.hpp"

namespace lamas {
namespace {

// One run of the LA engine written with the la_step.hpp functions only.
class ReferenceRun {
 public:
  ReferenceRun(GamePtr game, const RunConfig& config, LaVariant variant, std::uint64_t seed, int run)
      : game_(std::move(game)), config_(config), params_(LaParamsFromConfig(config, variant, *game_)),
        rng_(seed, static_cast<std::uint64_t>(run)), table_(*game_),
        dummies_(*game_, variant.use_dummies ? ResolveDummyStates(*game_, config.dummy_states) : 0,
                 config.dummy_mode, rng_),
        driver_(*game_, config_, rng_) {
    if (config.normalization == Normalization::kCumulative) history_.emplace(table_.num_automata());
  }

  EpisodeMetrics run_episode() {
    while (!driver_.episode_over()) {
      const StateId state = driver_.state();
      const std::uint64_t t = driver_.step();
      params_.entropy.set_K(driver_.K());
      std::vector<PendingUpdate> pending;
      RewardHistory* history = history_ ? &*history_ : nullptr;
      const ActorMove real = PlayActor(*game_, table_, rng_, t, 0, state);
      AppendReinforcements(*game_, table_, real, params_, history, pending);
      dummies_.acting_groups(state, acting_);
      for (int g : acting_) {
        const ActorMove dummy = PlayActor(*game_, table_, rng_, t, g + 1, dummies_.positions()[g]);
        AppendReinforcements(*game_, table_, dummy, params_, history, pending);
        dummies_.advance(g, dummy.outcome.next, game_->is_terminal(dummy.outcome.next), t);
      }
      dummies_.restart_blocked(t);
      ApplyUpdates(pending, params_.scheme, table_);
      driver_.record_step(real, static_cast<std::int64_t>(pending.size()));
    }
    return driver_.finish_episode(table_);
  }
  const ProbabilityTable& table() const { return table_; }

 private:
  GamePtr game_;
  RunConfig config_;
  LaParams params_;
  CounterRng rng_;
  ProbabilityTable table_;
  DummyAgents dummies_;
  std::optional<RewardHistory> history_;
  EpisodeDriver driver_;
  std::vector<int> acting_;
};

void ExpectSameRun(GamePtr game, const RunConfig& config, const std::string& algorithm, int episodes) {
  const LaVariant variant = *LaVariantByName(algorithm);
  LaLearner learner(game, config, variant, /*seed=*/5, /*run=*/1);
  ReferenceRun reference(game, config, variant, 5, 1);
  for (int e = 0; e < episodes; ++e) {
    const EpisodeMetrics a = learner.run_episode(e);
    const EpisodeMetrics b = reference.run_episode();
    ASSERT_TRUE(SameEpisode(a, b)) << algorithm << " episode " << e;
    ASSERT_EQ(learner.table().sha256(), reference.table().sha256()) << algorithm << " episode " << e;
  }
}

TEST(LaLearnerReference, CachedStepsEqualThePublicStepFunctionsOnGG1AndGG2) {
  RunConfig config;
  for (const char* algorithm : {"basic", "stigmergy", "entropy", "proposed"}) {
    ExpectSameRun(MakeGG1(), config, algorithm, 60);
    ExpectSameRun(MakeGG2(), config, algorithm, 60);
  }
}

TEST(LaLearnerReference, CachedStepsEqualThePublicStepFunctionsWithWalkingDummiesCumulativeRewardsAndGrowingK) {
  RunConfig config;
  config.dummy_mode = DummyMode::kWalking;
  config.dummy_states = 12;
  ExpectSameRun(MakeGG2(), config, "proposed", 60);
  config = RunConfig{};
  config.normalization = Normalization::kCumulative;
  ExpectSameRun(MakeGG1(), config, "proposed", 60);
  config = RunConfig{};
  config.K = 1.5;
  config.K_growth = 0.01;
  config.b = 0.005;  // L_R-eP
  ExpectSameRun(MakeGG2(/*two_way=*/true), config, "proposed", 60);
}

// A game too large for the OutcomeCache takes the game's own sample.
TEST(LaLearnerReference, UncachedStepsOnALargeGridEqualThePublicStepFunctions) {
  const GamePtr grid = MakeCornerGrid(9, 2);
  ASSERT_FALSE(OutcomeCache::Build(*grid).has_value());
  RunConfig config;
  config.dummy_states = 30;
  config.max_steps = 40;
  ExpectSameRun(grid, config, "proposed", 6);
}

TEST(LaLearnerReference, CachedStepsEqualThePublicStepFunctionsWithThreeAgents) {
  const GamePtr grid = MakeCornerGrid(3, 3);
  ASSERT_TRUE(OutcomeCache::Build(*grid).has_value());
  RunConfig config;
  config.dummy_states = 40;
  config.max_steps = 40;
  ExpectSameRun(grid, config, "proposed", 10);
}

// A run long enough for automata to converge: their losing probabilities and
// the entropies the signals read become subnormal, where the engine takes its
// exact shortcuts (a proved fixed point skipped, an L_R-I signal of a
// subnormal entropy taken as 0); the reference computes everything.
TEST(LaLearnerReference, CachedStepsEqualThePublicStepFunctionsOverARunLongEnoughToConverge) {
  RunConfig config;
  const LaVariant variant = *LaVariantByName("proposed");
  LaLearner learner(MakeGG1(), config, variant, /*seed=*/5, /*run=*/1);
  ReferenceRun reference(MakeGG1(), config, variant, 5, 1);
  // Until 40,000 steps (one run of the main configuration averages 26,500).
  for (int e = 0; learner.steps_taken() < 40'000; ++e) {
    const EpisodeMetrics a = learner.run_episode(e);
    const EpisodeMetrics b = reference.run_episode();
    ASSERT_TRUE(SameEpisode(a, b)) << "episode " << e;
    if (e % 200 == 199) {
      ASSERT_EQ(learner.table().sha256(), reference.table().sha256()) << "episode " << e;
    }
  }
  ASSERT_EQ(learner.table().sha256(), reference.table().sha256());
  int tiny_entropies = 0;
  for (AutomatonId id = 0; id < learner.table().num_automata(); ++id) {
    const double h = learner.table().entropy(id);
    tiny_entropies += h > 0.0 && internal::IsTinyNonNegative(h) ? 1 : 0;
  }
  EXPECT_GT(tiny_entropies, 10) << "the run should reach subnormal entropies";
}

}  // namespace
}  // namespace lamas
