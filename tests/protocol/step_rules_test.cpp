// The step's pieces against each other: an agent answering a step ahead of the
// store (RealActionAhead, from version t and its reinforcement of step t)
// draws the action RealAction draws from version t + 1.
#include <gtest/gtest.h>

#include "common/games/registry.hpp"
#include "common/protocol/step_rules.hpp"
#include "tests/protocol/tick_of.hpp"

namespace lamas::protocol {
namespace {

// Plays `steps` lockstep steps of GG1 as the store applies them; at each, both
// agents' actions one step ahead must equal those drawn from the next version.
// Dummies act on every third step only, so all three cases of the automaton
// read next (the agent's own update, a dummy group's, none) occur; the count
// of steps whose next action differs between versions t and t + 1 shows that
// the update was needed.
TEST(StepRules, AnActionAheadOfTheTableIsTheOneDrawnFromTheNextVersion) {
  RunConfig config;
  const RunSpec spec = MakeRunSpec(LoadGame("gg1"), config, /*seed=*/3, RunMode::kLockstep, /*run_id=*/1);
  const MarkovGame& game = *spec.game;
  DummyLayout layout(spec);
  ProbabilityTable table(game);
  const LaParams& params = spec.params();
  int differs = 0, own = 0, dummy = 0;
  StateId state = game.start_state();
  for (std::uint64_t step = 0; step < 3000; ++step) {
    const wire::Tick tick = TickOf(spec, step, state, step % 3 == 0);
    std::vector<int> joint;
    for (int i = 0; i < game.num_agents(); ++i) joint.push_back(RealAction(spec, table, step, state, i));
    const ActorMove move = RealTransition(spec, step, state, joint);
    std::vector<PendingUpdate> updates;
    for (int i = 0; i < game.num_agents(); ++i)
      updates.push_back(RealUpdate(spec, table, params, move, i));
    const std::vector<int> acting = layout.acting(state, tick.dummies_act());
    DummyUpdates(spec, table, layout, params, step, acting, updates);
    const StateId next_state = game.is_terminal(move.outcome.next) ? EpisodeStart(spec, step + 1) : move.outcome.next;
    const wire::Tick next = TickOf(spec, step + 1, next_state, false);
    std::vector<int> ahead;
    for (int i = 0; i < game.num_agents(); ++i) {
      ahead.push_back(RealActionAhead(spec, table, layout, params, tick, updates[i], next, i));
    }
    const int g = layout.group_at(next_state);
    own += next_state == state;
    dummy += next_state != state && g >= 0 && layout.acts(g, state, tick.dummies_act());
    ProbabilityTable before = table;
    ApplyUpdates(updates, spec.params().scheme, table);
    for (int i = 0; i < game.num_agents(); ++i) {
      ASSERT_EQ(ahead[i], RealAction(spec, table, step + 1, next_state, i)) << "step " << step << " agent " << i;
      differs += RealAction(spec, before, step + 1, next_state, i) != ahead[i];
    }
    state = next_state;
  }
  EXPECT_GT(own, 0);
  EXPECT_GT(dummy, 0);
  EXPECT_GT(differs, 0);
}

}  // namespace
}  // namespace lamas::protocol
