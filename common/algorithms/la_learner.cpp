#include "common/algorithms/la_learner.hpp"

#include <algorithm>

#include "common/core/error.hpp"

namespace lamas {

std::optional<LaVariant> LaVariantByName(const std::string& name) {
  if (name == "basic") return LaVariant{/*use_entropy=*/false, /*use_dummies=*/false};
  if (name == "stigmergy") return LaVariant{/*use_entropy=*/false, /*use_dummies=*/true};
  if (name == "entropy") return LaVariant{/*use_entropy=*/true, /*use_dummies=*/false};
  if (name == "proposed") return LaVariant{/*use_entropy=*/true, /*use_dummies=*/true};
  return std::nullopt;
}

namespace {

int DummyGroupsFor(const MarkovGame& game, const RunConfig& config, LaVariant variant) {
  const int groups = ResolveDummyStates(game, config.dummy_states);
  return variant.use_dummies ? groups : 0;
}

}  // namespace

LaLearner::LaLearner(GamePtr game, const RunConfig& config, LaVariant variant, std::uint64_t seed,
                     int run)
    : game_(std::move(game)),
      config_(config),
      params_(LaParamsFromConfig(config, variant, *game_)),
      rng_(seed, static_cast<std::uint64_t>(run)),
      table_(*game_),
      dummies_(*game_, DummyGroupsFor(*game_, config, variant), config.dummy_mode, rng_),
      driver_(*game_, config_, rng_),
      outcomes_(OutcomeCache::Build(*game_)),
      fixed_point_(params_.scheme.a) {
  if (config.normalization == Normalization::kCumulative) history_.emplace(table_.num_automata());
  reward_inaction_ = params_.scheme.b == 0.0;
  if (outcomes_) {
    next_of_.reserve(static_cast<std::size_t>(outcomes_->num_outcomes()));
    for (int k = 0; k < outcomes_->num_outcomes(); ++k) {
      const Outcome& o = outcomes_->outcome(k);
      next_of_.push_back({table_.automaton(o.next, 0), o.goal_mask});
    }
  }
  lanes_.resize(1);
  lanes_[0].pending.reserve(static_cast<std::size_t>(dummies_.num_groups() + 1) * game_->num_agents());
}

void LaLearner::set_step_threads(int threads, int min_groups_per_thread) {
  LAMAS_CHECK(threads >= 1 && min_groups_per_thread >= 1, "step threads");
  const int size = std::max(1, std::min(threads, dummies_.num_groups() / min_groups_per_thread));
  if (size == step_threads()) return;
  team_.reset();
  // The threads read entropies without writing them (step_on_team), so none may be stale.
  if (size > 1) {
    table_.refresh_entropies();
    team_ = std::make_unique<ThreadTeam>(size);
  }
  lanes_.resize(static_cast<std::size_t>(size));
  const std::size_t share = (static_cast<std::size_t>(dummies_.num_groups()) / size + 2) * game_->num_agents();
  for (Lane& lane : lanes_) lane.pending.reserve(share);
}

int LaLearner::play_cached(const StepDraws& draws, int actor, StateId from, RewardHistory* history,
                           std::array<int, kMaxAgents>& joint, Lane& lane) {
  std::vector<PendingUpdate>& pending = lane.pending;
  const int n = table_.num_agents();
  const AutomatonId first = table_.automaton(from, 0);
  // outcomes_->entry(from, joint), summed as the actions are drawn.
  const std::int32_t* stride = outcomes_->strides(from);
  std::int32_t entry = outcomes_->first_entry(from);
  for (int i = 0; i < n; ++i) {
    joint[i] = SelectAction(table_.probabilities(first + i), draws.action[i].uniform(actor));
    entry += joint[i] * stride[i];
  }
  std::int32_t k = outcomes_->only_outcome(entry);
  if (k < 0) k = outcomes_->pick(entry, draws.transition.uniform(actor));
  const NextOf next = next_of_[k];
  const AutomatonId next_first = next.first;
  // As AppendReinforcements: terminal states are exactly the states without automata.
  const bool next_terminal = next_first == kNoAutomaton;
  const double* rn = outcomes_->normalized_rewards(k);
  for (int i = 0; i < n; ++i) {
    const AutomatonId id = first + i;
    ReinforcementInput in;
    in.reached_own_goal = (next.goal_mask >> i) & 1u;
    in.next_terminal = next_terminal;
    // (The cumulative normalisation's sums take every reward, an update skipped below or not.)
    in.normalized_reward =
        history == nullptr
            ? rn[i]
            : NormalizeReward(history->add_and_mean(id, outcomes_->outcome(k).reward[i]),
                              params_.reward_bounds[i]);
    // An L_R-I update that changes nothing for the largest reward a (beta =
    // 0) changes nothing for any beta: m a(1 - beta) <= m a, rounded too
    // (RewardInactionKeeps, here as RewardInactionFixedPoint for w = a).
    // Half of a long GG1 run's updates are such fixed points; they are
    // counted, and neither signalled nor queued.
    if (reward_inaction_) {
      const std::span<const double> p = table_.probabilities(id);
      if (fixed_point_.keeps(p.data(), static_cast<int>(p.size()), joint[i])) {
        ++lane.unchanged;
        continue;
      }
    }
    in.use_entropy = params_.variant.use_entropy;
    if (!next_terminal && in.use_entropy) {
      in.next_entropy = table_.entropy(next_first + i);
      in.next_num_actions = table_.num_actions(next_first + i);
      // A converged next state's entropy is subnormal, and so is the signal,
      // rn H / Hmax^K <= H < 2^-1022: an L_R-I update reads it only as
      // 1 - beta, which rounds to 1 for every beta <= 2^-54. So beta = 0 gives
      // the update's very doubles without Eq. (13)'s integer arithmetic.
      if (reward_inaction_ && internal::IsTinyNonNegative(in.next_entropy)) {
        pending.push_back({id, joint[i], 0.0});
        continue;
      }
    }
    pending.push_back({id, joint[i], Reinforcement(in, params_.entropy)});
  }
  return k;
}

template <class Play>
ActorMove LaLearner::step(std::int64_t& updates, Play play) {
  const StateId state = driver_.state();
  const std::uint64_t t = driver_.step();  // the randomness key
  params_.entropy.set_K(driver_.K());
  Lane& lane = lanes_[0];
  lane.pending.clear();
  lane.unchanged = 0;
  RewardHistory* history = history_ ? &*history_ : nullptr;
  const StepDraws draws(rng_, t, table_.num_agents());
  ActorMove real;
  real.from = state;
  real.outcome = play(draws, /*actor=*/0, state, history, real.joint, lane);
  dummies_.acting_groups(state, acting_);
  std::array<int, kMaxAgents> joint{};
  const bool walking = dummies_.mode() == DummyMode::kWalking;  // anchored groups stay
  for (int g : acting_) {
    const StateId next = play(draws, g + 1, dummies_.positions()[g], history, joint, lane).next;
    if (walking) dummies_.advance(g, next, table_.automaton(next, 0) == kNoAutomaton, t);
  }
  dummies_.restart_blocked(t);
  for (const PendingUpdate& u : lane.pending) table_.update_lazy(u.automaton, u.action, u.beta, params_.scheme);
  updates = static_cast<std::int64_t>(lane.pending.size()) + lane.unchanged;
  return real;
}

// The same step in shares. Race-free by design S5 and DummyAgents: the acting
// groups stand on distinct states, none on the real agents', so every
// automaton is updated (and its reward history written) by at most one actor,
// and so by one thread; between the two phases every thread only reads the
// table, whose entropies step_on_team never leaves stale. A group's advance
// writes only its own position. The doubles do not depend on the order in
// which the updates are applied, since no automaton has two in one step.
template <class Play>
ActorMove LaLearner::step_on_team(std::int64_t& updates, Play play) {
  const StateId state = driver_.state();
  const std::uint64_t t = driver_.step();  // the randomness key
  params_.entropy.set_K(driver_.K());
  RewardHistory* history = history_ ? &*history_ : nullptr;
  const StepDraws draws(rng_, t, table_.num_agents());
  ActorMove real;
  real.from = state;
  const bool walking = dummies_.mode() == DummyMode::kWalking;
  // Anchored groups come in their states' order (DummyAgents::acting_groups),
  // so each thread's share of the automata lies together and two threads
  // seldom write one cache line.
  dummies_.acting_groups(state, acting_);
  const std::size_t groups = acting_.size();
  const auto shares = static_cast<std::size_t>(team_->size());
  team_->run([&](int member) {
    Lane& lane = lanes_[member];
    lane.pending.clear();
    lane.unchanged = 0;
    if (member == 0) real.outcome = play(draws, /*actor=*/0, state, history, real.joint, lane);
    std::array<int, kMaxAgents> joint{};
    const auto k = static_cast<std::size_t>(member);
    for (std::size_t j = groups * k / shares; j < groups * (k + 1) / shares; ++j) {
      const int g = acting_[j];
      const StateId from = dummies_.positions()[g];
      const StateId next = play(draws, g + 1, from, history, joint, lane).next;
      if (walking) dummies_.advance(g, next, table_.automaton(next, 0) == kNoAutomaton, t);
    }
  });
  dummies_.restart_blocked(t);
  team_->run([&](int member) {
    for (const PendingUpdate& u : lanes_[member].pending) table_.update(u.automaton, u.action, u.beta, params_.scheme);
  });
  updates = 0;
  for (const Lane& lane : lanes_)
    updates += static_cast<std::int64_t>(lane.pending.size()) + lane.unchanged;
  return real;
}

ActorMove LaLearner::step(std::int64_t& updates) {
  const auto cached = [this](const StepDraws& draws, int actor, StateId from,
                             RewardHistory* history, std::array<int, kMaxAgents>& joint,
                             Lane& lane) -> const Outcome& {
    return outcomes_->outcome(play_cached(draws, actor, from, history, joint, lane));
  };
  const auto sampled = [this](const StepDraws& draws, int actor, StateId from, RewardHistory* history,
                              std::array<int, kMaxAgents>& joint, Lane& lane) -> const Outcome& {
    lane.move = PlayActor(*game_, table_, draws, actor, from);
    AppendReinforcements(*game_, table_, lane.move, params_, history, lane.pending);
    joint = lane.move.joint;
    return lane.move.outcome;
  };
  if (team_) return outcomes_ ? step_on_team(updates, cached) : step_on_team(updates, sampled);
  return outcomes_ ? step(updates, cached) : step(updates, sampled);
}

EpisodeMetrics LaLearner::run_episode(int episode) {
  LAMAS_CHECK(episode == driver_.episode(), "episodes are played in order");
  while (!driver_.episode_over()) {
    std::int64_t updates = 0;
    const ActorMove move = step(updates);
    driver_.record_step(move, updates);
  }
  return driver_.finish_episode(table_);
}

JointPolicy GreedyPolicy(const MarkovGame& game, const ProbabilityTable& table) {
  JointPolicy policy(game.num_states(), game.num_agents());
  for (AutomatonId id = 0; id < table.num_automata(); ++id) {
    policy.set_action(table.state_of(id), table.agent_of(id), GreedyAction(table.probabilities(id)));
  }
  return policy;
}

JointPolicy LaLearner::greedy_policy() const { return GreedyPolicy(*game_, table_); }

}  // namespace lamas
