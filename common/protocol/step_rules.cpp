#include "common/protocol/step_rules.hpp"

#include <optional>

#include "common/core/error.hpp"

namespace lamas::protocol {
namespace {

int RealActionOn(const RunSpec& spec, std::span<const double> probabilities, std::uint64_t step, int agent) {
  return SelectAction(probabilities, spec.rng().uniform(step, Stream::kActionSelection, /*actor=*/0, agent));
}

}  // namespace

DummyLayout::DummyLayout(const RunSpec& spec)
    : rng_(spec.rng()),
      dummies_(*spec.game, spec.dummy_groups, spec.config.dummy_mode, rng_),
      group_of_state_(spec.game->num_states(), -1) {
  LAMAS_CHECK(spec.config.dummy_mode == DummyMode::kAnchored || spec.dummy_groups == 0,
              "the networked system places anchored dummies only");
  for (int g = 0; g < num_groups(); ++g) group_of_state_[position(g)] = g;
}

const std::vector<int>& DummyLayout::acting(StateId old_state, bool dummies_act) {
  if (!dummies_act) {
    acting_.clear();
    return acting_;
  }
  dummies_.acting_groups(old_state, acting_);
  return acting_;
}

StateId EpisodeStart(const RunSpec& spec, std::uint64_t step) {
  const MarkovGame& game = *spec.game;
  if (spec.config.start == StartMode::kFixed) return game.start_state();
  const std::vector<StateId> starts = game.random_start_states();
  LAMAS_CHECK(!starts.empty(), "the game has no random start states");
  return starts[spec.rng().below(starts.size(), step, Stream::kStartState, 0, 0)];
}

int RealAction(const RunSpec& spec, const ProbabilityTable& table, std::uint64_t step,
               StateId state, int agent) {
  const AutomatonId id = table.automaton(state, agent);
  LAMAS_CHECK(id != kNoAutomaton, "a real action in a non-terminal state");
  return RealActionOn(spec, table.probabilities(id), step, agent);
}

int RealActionAhead(const RunSpec& spec, const ProbabilityTable& table, const DummyLayout& layout,
                    const LaParams& params, const wire::Tick& tick, const PendingUpdate& own,
                    const wire::Tick& next, int agent) {
  LAMAS_CHECK(next.step() == tick.step() + 1, "an action one step ahead of the table");
  const StateId state = next.old_state();
  const AutomatonId id = table.automaton(state, agent);
  LAMAS_CHECK(id != kNoAutomaton, "a real action in a non-terminal state");
  const std::span<const double> before = table.probabilities(id);
  std::vector<double> p(before.begin(), before.end());
  std::optional<PendingUpdate> update;
  if (own.automaton == id) {
    update = own;
  } else if (const int g = layout.group_at(state); g >= 0 && layout.acts(g, tick.old_state(), tick.dummies_act())) {
    std::vector<PendingUpdate> dummies;
    const int groups[] = {g};
    DummyUpdates(spec, table, layout, params, tick.step(), groups, dummies);
    update = dummies.at(static_cast<std::size_t>(agent));
    LAMAS_CHECK(update->automaton == id, "a dummy group updates its state's automata agent by agent");
  }
  if (update) UpdateSModel(p, update->action, update->beta, params.scheme);
  return RealActionOn(spec, p, next.step(), agent);
}

ActorMove RealTransition(const RunSpec& spec, std::uint64_t step, StateId state,
                         std::span<const int> joint) {
  ActorMove move;
  move.from = state;
  std::copy(joint.begin(), joint.end(), move.joint.begin());
  move.outcome = spec.game->sample(state, joint,
                                   spec.rng().uniform(step, Stream::kTransition, /*actor=*/0, -1));
  return move;
}

wire::Transition ToTransition(const RunSpec& spec, std::uint64_t episode, std::uint64_t step,
                              const ActorMove& move) {
  const int n = spec.game->num_agents();
  wire::Transition out;
  out.run_id(spec.run_id);
  out.episode(static_cast<std::uint32_t>(episode));
  out.step(step);
  out.old_state(move.from);
  for (int i = 0; i < n; ++i) {
    out.joint_action().push_back(static_cast<std::uint8_t>(move.joint[i]));
    out.rewards().push_back(move.outcome.reward[i]);
  }
  out.new_state(move.outcome.next);
  out.goal_mask(move.outcome.goal_mask);
  out.terminal(spec.game->is_terminal(move.outcome.next));
  out.collision(move.outcome.collision);
  return out;
}

ActorMove FromTransition(const RunSpec& spec, const wire::Transition& in) {
  const MarkovGame& game = *spec.game;
  const int n = game.num_agents();
  if (static_cast<int>(in.joint_action().size()) != n || static_cast<int>(in.rewards().size()) != n ||
      in.old_state() < 0 || in.old_state() >= game.num_states() || in.new_state() < 0 ||
      in.new_state() >= game.num_states() || game.is_terminal(in.old_state())) {
    throw UsageError("Transition of step " + std::to_string(in.step()) + " does not fit the game");
  }
  ActorMove move;
  move.from = in.old_state();
  for (int i = 0; i < n; ++i) {
    move.joint[i] = in.joint_action()[i];
    if (move.joint[i] >= game.num_actions(move.from, i)) {
      throw UsageError("Transition of step " + std::to_string(in.step()) + ": action out of range");
    }
    move.outcome.reward[i] = in.rewards()[i];
  }
  move.outcome.next = in.new_state();
  move.outcome.goal_mask = in.goal_mask();
  move.outcome.collision = in.collision();
  return move;
}

PendingUpdate RealUpdate(const RunSpec& spec, const ProbabilityTable& table, const LaParams& params,
                         const ActorMove& move, int agent) {
  std::vector<PendingUpdate> updates;
  AppendReinforcements(*spec.game, table, move, params, nullptr, updates);
  return updates.at(static_cast<std::size_t>(agent));
}

void DummyUpdates(const RunSpec& spec, const ProbabilityTable& table, const DummyLayout& layout,
                  const LaParams& params, std::uint64_t step, std::span<const int> groups,
                  std::vector<PendingUpdate>& out) {
  const StepDraws draws(spec.rng(), step, spec.game->num_agents());  // shared by every group
  for (int g : groups) {
    const ActorMove move = PlayActor(*spec.game, table, draws, g + 1, layout.position(g));
    AppendReinforcements(*spec.game, table, move, params, nullptr, out);
  }
}

void ExpectedUpdates(const ProbabilityTable& table, StateId old_state,
                     std::span<const int> acting, const DummyLayout& layout,
                     std::vector<AutomatonId>& out) {
  out.clear();
  const int n = table.num_agents();
  for (int i = 0; i < n; ++i) out.push_back(table.automaton(old_state, i));
  for (int g : acting) {
    for (int i = 0; i < n; ++i) out.push_back(table.automaton(layout.position(g), i));
  }
}

wire::Reinforcement ToWire(const PendingUpdate& update) {
  wire::Reinforcement out;
  out.automaton(static_cast<std::uint32_t>(update.automaton));
  out.action(static_cast<std::uint8_t>(update.action));
  out.beta(update.beta);
  return out;
}

}  // namespace lamas::protocol
