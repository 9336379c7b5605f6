#include "common/algorithms/outcome_cache.hpp"

#include <gtest/gtest.h>

#include "common/automata/reinforcement.hpp"
#include "common/games/grid_games.hpp"
#include "common/games/matrix_games.hpp"

namespace lamas {
namespace {

void ExpectSameOutcome(const Outcome& a, const Outcome& b, const std::string& where) {
  EXPECT_EQ(a.next, b.next) << where;
  EXPECT_EQ(a.goal_mask, b.goal_mask) << where;
  EXPECT_EQ(a.collision, b.collision) << where;
  for (int i = 0; i < kMaxAgents; ++i) EXPECT_EQ(a.reward[i], b.reward[i]) << where;
}

// pick() over the cache equals the game's own sample() for every (state, joint
// action) and draws around every cumulative boundary, and each cached
// normalised reward is NormalizeReward's.
void ExpectCacheReplaysSample(const MarkovGame& game) {
  const std::optional<OutcomeCache> cache = OutcomeCache::Build(game);
  ASSERT_TRUE(cache.has_value()) << game.name();
  const double draws[] = {0.0, 1e-300, 0.1, 0.25, 0.4999999999999999, 0.5, 0.5000000000000001, 0.75,
                          0.9, 0.9999999999999999};
  std::vector<Outcome> all;
  for (const StateId s : NonTerminalStates(game)) {
    ForEachJointAction(game, s, [&](std::span<const int> joint) {
      const std::int32_t e = cache->entry(s, joint.data());
      game.outcomes(s, joint, all);
      EXPECT_EQ(cache->only_outcome(e) < 0, all.size() > 1);
      if (all.size() == 1) {
        EXPECT_EQ(cache->only_outcome(e), cache->pick(e, 0.5));
      }
      for (const double u : draws) {
        const int k = cache->pick(e, u);
        const std::string where = game.name() + " state " + std::to_string(s) + " u " + std::to_string(u);
        ExpectSameOutcome(cache->outcome(k), game.sample(s, joint, u), where);
        for (int i = 0; i < game.num_agents(); ++i) {
          EXPECT_EQ(cache->normalized_reward(k, i),
                    NormalizeReward(cache->outcome(k).reward[i], game.reward_bounds(i)))
              << where;
        }
      }
    });
  }
}

TEST(OutcomeCache, PickEqualsTheGamesSampleOnTheGridGames) {
  ExpectCacheReplaysSample(*MakeGG1());
  ExpectCacheReplaysSample(*MakeGG2());
  ExpectCacheReplaysSample(*MakeGG2(/*two_way=*/true));
}

TEST(OutcomeCache, PickEqualsTheGamesSampleOnTheMatrixGames) {
  for (const char* name : {"pd", "climbing", "pennies", "coordination"}) {
    ExpectCacheReplaysSample(*MakeMatrixGame(MatrixGameSpecByName(name)));
  }
}

}  // namespace
}  // namespace lamas
