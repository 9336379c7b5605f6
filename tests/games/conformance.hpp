// File: conformance.hpp
// The one conformance check every MarkovGame passes (style anchors §6.6), for any
// game: it includes only common/core. It checks the contracts of markov_game.hpp:
// * every state has a non-empty name and picture; terminal states have no actions,
//   non-terminal ones at least one per agent, with non-empty, distinct names;
// * the start state and the random start states are non-terminal;
// * outcomes() replaces its output, its probabilities are positive and sum to 1
//   within 1e-12, next states are in range, rewards lie within the declared bounds,
//   goal bits name real agents and a reached goal ends the episode (design S8);
// * outcomes() gives the same list on every call;
// * sample(u) equals the cumulative walk over outcomes() at every cumulative
//   boundary, just below it, at 0, just below 1 and at random u.
// Joint actions are checked exhaustively when the game has at most
// kExhaustiveTuples state-action tuples; otherwise every joint action of the states
// random play (CounterRng, seeded) visits, until kExhaustiveTuples of them are
// checked, and then the played joint action only (to keep the test fast).
//
// Example:
//   TEST(MyGame, Conforms) { ExpectConformingGame(*MakeMyGame(), /*episodes=*/100, /*seed=*/1); }
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <set>
#include <span>
#include <sstream>
#include <string>
#include <vector>

#include "common/core/counter_rng.hpp"
#include "common/core/markov_game.hpp"

namespace lamas {
namespace conformance {

inline constexpr std::int64_t kExhaustiveTuples = 20000;
inline constexpr int kMaxEpisodeSteps = 200;
inline constexpr int kRandomUniforms = 8;

inline std::string Describe(const MarkovGame& game, StateId s, std::span<const int> joint) {
  std::ostringstream out;
  out << game.name() << " state " << s << " " << game.state_name(s) << " joint [";
  for (std::size_t i = 0; i < joint.size(); ++i) out << (i ? " " : "") << joint[i];
  out << "]";
  return out.str();
}

// The documented meaning of sample(): the first outcome whose cumulative
// probability exceeds u, or the last one.
inline const Outcome& Walk(const std::vector<Outcome>& all, double u) {
  double cumulative = 0.0;
  for (const Outcome& o : all) {
    cumulative += o.probability;
    if (u < cumulative) return o;
  }
  return all.back();
}

inline void ExpectSameOutcome(const Outcome& want, const Outcome& got, int num_agents,
                              const std::string& where) {
  ASSERT_EQ(want.next, got.next) << where;
  ASSERT_EQ(want.probability, got.probability) << where;
  ASSERT_EQ(want.goal_mask, got.goal_mask) << where;
  ASSERT_EQ(want.collision, got.collision) << where;
  for (int i = 0; i < num_agents; ++i) ASSERT_EQ(want.reward[i], got.reward[i]) << where;
}

inline void CheckState(const MarkovGame& game, StateId s) {
  const std::string where = game.name() + " state " + std::to_string(s);
  ASSERT_FALSE(game.state_name(s).empty()) << where;
  ASSERT_FALSE(game.render(s).empty()) << where;
  for (int i = 0; i < game.num_agents(); ++i) {
    const int count = game.num_actions(s, i);
    if (game.is_terminal(s)) {
      ASSERT_EQ(count, 0) << where << " is terminal but agent " << i << " has actions";
      continue;
    }
    ASSERT_GE(count, 1) << where << ": agent " << i << " has no action";
    std::set<std::string> names;
    for (int a = 0; a < count; ++a) {
      const std::string name = game.action_name(s, i, a);
      ASSERT_FALSE(name.empty()) << where;
      ASSERT_TRUE(names.insert(name).second) << where << ": agent " << i << " repeats " << name;
    }
  }
}

inline void CheckSampling(const MarkovGame& game, StateId s, std::span<const int> joint,
                          const std::vector<Outcome>& all, const CounterRng& rng,
                          const std::string& where) {
  std::vector<double> us = {0.0, 0.5, std::nextafter(1.0, 0.0)};
  double cumulative = 0.0;
  for (const Outcome& o : all) {
    cumulative += o.probability;
    us.push_back(cumulative);
    us.push_back(std::nextafter(cumulative, 0.0));
  }
  for (int k = 0; k < kRandomUniforms; ++k) us.push_back(rng.uniform(k, Stream::kTransition, s, -1));
  for (double u : us) {
    if (u >= 1.0) continue;
    ExpectSameOutcome(Walk(all, u), game.sample(s, joint, u), game.num_agents(),
                      where + " u=" + std::to_string(u));
    if (::testing::Test::HasFatalFailure()) return;
  }
}

inline void CheckJointAction(const MarkovGame& game, StateId s, std::span<const int> joint,
                             const CounterRng& rng) {
  const std::string where = Describe(game, s, joint);
  std::vector<Outcome> all(3);  // outcomes() must replace, not append
  all[0].probability = 7.0;
  game.outcomes(s, joint, all);
  ASSERT_FALSE(all.empty()) << where;
  double total = 0.0;
  for (const Outcome& o : all) {
    ASSERT_GT(o.probability, 0.0) << where;
    total += o.probability;
    ASSERT_GE(o.next, 0) << where;
    ASSERT_LT(o.next, game.num_states()) << where;
    ASSERT_EQ(o.goal_mask >> game.num_agents(), 0u) << where << ": goal bit of no agent";
    if (o.goal_mask != 0) {
      ASSERT_TRUE(game.is_terminal(o.next)) << where << ": reaching a goal must end the episode";
    }
    for (int i = 0; i < game.num_agents(); ++i) {
      const RewardBounds bounds = game.reward_bounds(i);
      ASSERT_GE(o.reward[i], bounds.min) << where << " agent " << i;
      ASSERT_LE(o.reward[i], bounds.max) << where << " agent " << i;
    }
  }
  ASSERT_NEAR(total, 1.0, 1e-12) << where;
  std::vector<Outcome> again;
  game.outcomes(s, joint, again);
  ASSERT_EQ(again.size(), all.size()) << where << ": outcomes() is not deterministic";
  for (std::size_t k = 0; k < all.size(); ++k) {
    ExpectSameOutcome(all[k], again[k], game.num_agents(), where + " (repeated call)");
  }
  CheckSampling(game, s, joint, all, rng, where);
}

inline void CheckAllJointActions(const MarkovGame& game, StateId s, const CounterRng& rng) {
  ForEachJointAction(game, s, [&](std::span<const int> joint) {
    if (!::testing::Test::HasFatalFailure()) CheckJointAction(game, s, joint, rng);
  });
}

inline void CheckGameWide(const MarkovGame& game) {
  ASSERT_FALSE(game.name().empty());
  ASSERT_GE(game.num_agents(), 1);
  ASSERT_LE(game.num_agents(), kMaxAgents);
  ASSERT_GT(game.num_states(), 0);
  ASSERT_GE(game.start_state(), 0);
  ASSERT_LT(game.start_state(), game.num_states());
  ASSERT_FALSE(game.is_terminal(game.start_state())) << game.name() << ": terminal start";
  for (int i = 0; i < game.num_agents(); ++i) {
    const RewardBounds bounds = game.reward_bounds(i);
    ASSERT_TRUE(std::isfinite(bounds.min) && std::isfinite(bounds.max)) << game.name();
    ASSERT_LT(bounds.min, bounds.max) << game.name() << ": rewards cannot be normalised";
  }
  const std::vector<StateId> starts = game.random_start_states();
  ASSERT_FALSE(starts.empty()) << game.name();
  for (StateId s : starts) {
    ASSERT_TRUE(s >= 0 && s < game.num_states() && !game.is_terminal(s)) << game.name() << " " << s;
  }
}

}  // namespace conformance

// Random play-outs plus exhaustive structural checks; see the file comment.
inline void ExpectConformingGame(const MarkovGame& game, int episodes, std::uint64_t seed) {
  using namespace conformance;
  const CounterRng rng(seed, /*run=*/0);
  CheckGameWide(game);
  for (StateId s = 0; s < game.num_states() && !::testing::Test::HasFatalFailure(); ++s) {
    CheckState(game, s);
  }
  if (::testing::Test::HasFatalFailure()) return;
  const bool exhaustive = CountStateActionTuples(game) <= kExhaustiveTuples;
  std::vector<bool> checked(game.num_states(), false);
  std::int64_t budget = kExhaustiveTuples;
  const auto check_state = [&](StateId s) {
    if (checked[s] || budget <= 0) return;
    checked[s] = true;
    std::int64_t tuples = 1;
    for (int i = 0; i < game.num_agents(); ++i) tuples *= game.num_actions(s, i);
    budget -= tuples;
    CheckAllJointActions(game, s, rng);
  };
  if (exhaustive) {
    for (StateId s : NonTerminalStates(game)) {
      check_state(s);
      if (::testing::Test::HasFatalFailure()) return;
    }
  }
  const std::vector<StateId> starts = game.random_start_states();
  std::uint64_t step = 0;
  std::vector<int> joint(game.num_agents());
  std::vector<Outcome> all;
  for (int e = 0; e < episodes; ++e) {
    StateId s = e % 2 == 0 ? game.start_state()
                           : starts[rng.below(starts.size(), e, Stream::kStartState, 0, 0)];
    for (int t = 0; t < kMaxEpisodeSteps && !game.is_terminal(s); ++t, ++step) {
      check_state(s);
      if (::testing::Test::HasFatalFailure()) return;
      for (int i = 0; i < game.num_agents(); ++i) {
        joint[i] = int(rng.below(game.num_actions(s, i), step, Stream::kActionSelection, s, i));
      }
      const double u = rng.uniform(step, Stream::kTransition, s, 0);
      CheckJointAction(game, s, joint, rng);
      if (::testing::Test::HasFatalFailure()) return;
      game.outcomes(s, joint, all);
      const Outcome got = game.sample(s, joint, u);
      ExpectSameOutcome(Walk(all, u), got, game.num_agents(), Describe(game, s, joint));
      if (::testing::Test::HasFatalFailure()) return;
      s = got.next;
    }
  }
}

}  // namespace lamas
