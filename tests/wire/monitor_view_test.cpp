// `lamas monitor`'s view tells the truth (issue 11): a reward line with its
// scale for every agent, the time left, the Nash-path status of the greedy
// policy from the store's shards, "finished" once the last episode is in, and
// a secure run it cannot read named as such. In process, on render()'s text.
#include <gtest/gtest.h>

#include "common/automata/probability_table.hpp"
#include "common/games/registry.hpp"
#include "common/net/monitor_view.hpp"
#include "common/protocol/run_spec.hpp"
#include "common/protocol/table_replica.hpp"

namespace lamas::net::testing {
namespace {

protocol::RunSpec Gg1Spec(int episodes) {
  RunConfig config;
  config.episodes = episodes;
  return protocol::MakeRunSpec(LoadGame("gg1"), config, /*seed=*/1, protocol::RunMode::kLockstep, /*run_id=*/7);
}

wire::EpisodeReport Report(std::uint32_t episode, double reward_1, double reward_2) {
  wire::EpisodeReport r;
  r.run_id(7);
  r.episode(episode);
  r.steps(10);
  r.rewards({reward_1, reward_2});
  return r;
}

TEST(MonitorView, ShowsARewardLineWithItsScaleForEveryAgent) {
  const protocol::RunSpec spec = Gg1Spec(100);
  MonitorView view;
  view.on_game_spec(protocol::ToGameSpec(spec));
  view.on_episode(Report(0, -5, 20), 0.0);
  view.on_episode(Report(1, 100, 60), 1.0);
  const std::string text = view.render(1.0);
  EXPECT_NE(text.find("\nreward a1    \u2581\u2588  \u2581 -5 .. \u2588 100, last 100.0\n"), std::string::npos) << text;
  EXPECT_NE(text.find("\nreward a2    \u2581\u2588  \u2581 20 .. \u2588 60, last 60.0\n"), std::string::npos) << text;
}

TEST(MonitorView, ShowsTheTimeLeftFromTheEpisodesPerSecond) {
  MonitorView view;
  view.on_game_spec(protocol::ToGameSpec(Gg1Spec(100)));
  for (std::uint32_t e = 0; e < 10; ++e) view.on_episode(Report(e, 0, 0), 0.5 * e);  // 2 episodes/s
  // 90 episodes left at 2 per second.
  EXPECT_NE(view.render(4.5).find("\ntime left    45 s\n"), std::string::npos) << view.render(4.5);
  EXPECT_FALSE(view.finished());
}

TEST(MonitorView, HistoryThatArrivesAtOnceDoesNotCountAsSpeed) {
  MonitorView view;
  view.on_game_spec(protocol::ToGameSpec(Gg1Spec(100)));
  for (std::uint32_t e = 0; e < 40; ++e) view.on_episode(Report(e, 0, 0), 1.0);  // a late monitor's history
  EXPECT_FALSE(view.steps_per_second().has_value());
  view.on_episode(Report(40, 0, 0), 2.0);  // then one episode of 10 steps a second later
  ASSERT_TRUE(view.steps_per_second().has_value());
  EXPECT_DOUBLE_EQ(*view.steps_per_second(), 10.0);
  EXPECT_NE(view.render(2.0).find("\ntime left    59 s\n"), std::string::npos) << view.render(2.0);
}

TEST(MonitorView, SaysFinishedWithTheFinalFiguresOnceTheLastEpisodeIsIn) {
  MonitorView view;
  view.on_game_spec(protocol::ToGameSpec(Gg1Spec(3)));
  for (std::uint32_t e = 0; e < 3; ++e) view.on_episode(Report(e, 100, 100), 2.0 * e);
  EXPECT_TRUE(view.finished());
  const std::string text = view.render(4.0);
  EXPECT_NE(text.find("  lockstep  finished\n"), std::string::npos) << text;
  EXPECT_NE(text.find("\nepisode      3 / 3\n"), std::string::npos) << text;
  EXPECT_NE(text.find("\ntime         4 s seen by this monitor; finished\n"), std::string::npos) << text;
}

TEST(MonitorView, ANewRunAfterAFinishedOneIsShownFromItsStart) {  // what --follow relies on
  MonitorView view;
  view.on_game_spec(protocol::ToGameSpec(Gg1Spec(2)));
  for (std::uint32_t e = 0; e < 2; ++e) view.on_episode(Report(e, 100, 100), e);
  ASSERT_TRUE(view.finished());
  protocol::RunSpec next = Gg1Spec(2);
  next.run_id = 8;
  view.on_game_spec(protocol::ToGameSpec(next));
  EXPECT_FALSE(view.finished());
  EXPECT_EQ(view.run_id(), std::optional<std::uint64_t>(8));
  EXPECT_NE(view.render(3).find("\nepisode      0 / 2\n"), std::string::npos) << view.render(3);
}

TEST(MonitorView, JudgesTheGreedyPolicyOfTheStoresShards) {
  const protocol::RunSpec spec = Gg1Spec(10);
  MonitorView view;
  view.on_game_spec(protocol::ToGameSpec(spec));
  EXPECT_NE(view.render(0).find("\nNash path    - (waiting for the whole table)\n"), std::string::npos);
  // The uniform table: every greedy action is the lowest index, which walks
  // no agent to its goal in GG1.
  const ProbabilityTable uniform(*spec.game);
  for (std::uint32_t s = 0; s < protocol::NumShards(spec); ++s) {
    view.on_shard(protocol::MakeShard(spec, uniform, s, /*version=*/0, /*agent_steps=*/0));
  }
  EXPECT_NE(view.render(0).find("\nNash path    not yet: the greedy policy misses a Nash path\n"), std::string::npos)
      << view.render(0);
}

TEST(MonitorView, ParticipantsWithoutAReadableGameSpecAreCalledAProbablySecureRun) {
  MonitorView view;
  EXPECT_NE(view.render(0).find("run (waiting for a GameSpec)\n"), std::string::npos);
  view.on_participants(6);
  EXPECT_TRUE(view.unreadable_run());
  EXPECT_EQ(view.render(0).rfind("run (6 participants seen, but no GameSpec can be read: the run is probably "
                                 "secure; give --security DIR)\n",
                                 0),
            0u)
      << view.render(0);
  view.on_game_spec(protocol::ToGameSpec(Gg1Spec(10)));
  EXPECT_FALSE(view.unreadable_run());
}

}  // namespace
}  // namespace lamas::net::testing
