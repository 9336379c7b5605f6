#include "common/algorithms/la_step.hpp"

#include "common/automata/reinforcement.hpp"
#include "common/core/error.hpp"
#include "common/core/number_text.hpp"

namespace lamas {

LaParams LaParamsFromConfig(const RunConfig& config, LaVariant variant, const MarkovGame& game) {
  LaParams params;
  params.scheme = LinearScheme{config.a, config.b};
  ValidateScheme(params.scheme);
  if (!(config.K >= 0.0)) throw ParameterError("K", "must be >= 0, got " + ShortestText(config.K));
  params.entropy.set_K(config.K);
  params.variant = variant;
  params.normalization = config.normalization;
  for (int i = 0; i < game.num_agents(); ++i) params.reward_bounds[i] = game.reward_bounds(i);
  return params;
}

StepDraws::StepDraws(const CounterRng& rng, std::uint64_t step, int num_agents)
    : transition(rng.key(step, Stream::kTransition, -1)) {
  for (int i = 0; i < num_agents; ++i) action[i] = rng.key(step, Stream::kActionSelection, i);
}

ActorMove PlayActor(const MarkovGame& game, const ProbabilityTable& table, const StepDraws& draws,
                    int actor, StateId from) {
  ActorMove move;
  move.from = from;
  const int n = table.num_agents();
  for (int i = 0; i < n; ++i) {
    const AutomatonId id = table.automaton(from, i);
    move.joint[i] = SelectAction(table.probabilities(id), draws.action[i].uniform(actor));
  }
  move.outcome = game.sample(from, std::span<const int>(move.joint.data(), n),
                             draws.transition.uniform(actor));
  return move;
}

ActorMove PlayActor(const MarkovGame& game, const ProbabilityTable& table, const CounterRng& rng,
                    std::uint64_t step, int actor, StateId from) {
  return PlayActor(game, table, StepDraws(rng, step, table.num_agents()), actor, from);
}

void AppendReinforcements(const MarkovGame& game, const ProbabilityTable& table,
                          const ActorMove& move, const LaParams& params, RewardHistory* history,
                          std::vector<PendingUpdate>& out) {
  const StateId next = move.outcome.next;
  // Terminal states are exactly the states without automata.
  const bool next_terminal = table.automaton(next, 0) == kNoAutomaton;
  const bool cumulative = params.normalization == Normalization::kCumulative;
  LAMAS_CHECK(!cumulative || history != nullptr, "cumulative normalisation needs a reward history");
  LAMAS_CHECK(table.num_agents() == game.num_agents(), "a table of another game");
  const int n = table.num_agents();
  for (int i = 0; i < n; ++i) {
    const AutomatonId id = table.automaton(move.from, i);
    double reward = move.outcome.reward[i];
    if (cumulative) reward = history->add_and_mean(id, reward);
    ReinforcementInput in;
    in.reached_own_goal = move.outcome.reached_goal(i);
    in.next_terminal = next_terminal;
    in.normalized_reward = NormalizeReward(reward, params.reward_bounds[i]);
    in.use_entropy = params.variant.use_entropy;
    if (!next_terminal && in.use_entropy) {
      const AutomatonId next_id = table.automaton(next, i);
      in.next_entropy = table.entropy(next_id);
      in.next_num_actions = table.num_actions(next_id);
    }
    out.push_back({id, move.joint[i], Reinforcement(in, params.entropy)});
  }
}

void ApplyUpdates(std::span<const PendingUpdate> updates, const LinearScheme& scheme,
                  ProbabilityTable& table) {
  for (const PendingUpdate& u : updates) table.update_lazy(u.automaton, u.action, u.beta, scheme);
}

}  // namespace lamas
