// The real agent (machines.hpp): answers the referee's Tick with its action,
// drawn from the table as it was at the start of the step (lockstep: exactly
// version `step`; async: a table holding the agents' own updates up to
// max_staleness steps back, or whatever it has after staleness_wait), and the
// Transition with its reinforcement. Lockstep: Tick(t + 1) comes with
// Transition(t); the agent answers it from version t and its reinforcement of
// step t (RealActionAhead: the one automaton it reads as step t leaves it),
// without waiting for the store's version t + 1, when it has answered Tick(t)
// and reinforced step t on version t. Async: the agent's replica holds its
// own updates from the moment it makes them (TableReplica::apply_own), so the
// store's table may lag max_staleness steps behind without the agent's table
// lacking any of its own updates.
#include <map>
#include <optional>

#include "common/algorithms/episode_driver.hpp"
#include "common/core/error.hpp"
#include "common/protocol/machines.hpp"
#include "common/protocol/spec_gate.hpp"
#include "common/protocol/stall_notice.hpp"
#include "common/protocol/step_rules.hpp"
#include "common/protocol/table_replica.hpp"

namespace lamas::protocol {

class AgentMachine::Impl {
 public:
  explicit Impl(AgentConfig config) : config_(std::move(config)), gate_(config_.run_id, config_.expect_game_hash) {}

  void on_input(Time now, const Input& input, Outbox& out) {
    if (finished_) return;
    if (!gate_.spec()) {
      if (!gate_.admit(input)) return;
      begin(*gate_.spec());
      gate_.replay([&](const Input& held) { on_input(now, held, out); });
      return;
    }
    if (const auto* shard = SampleOf<wire::AutomatonShard>(input)) {
      replica_->apply(*shard);
    } else if (const auto* tick = SampleOf<wire::Tick>(input)) {
      if (tick->run_id() != spec().run_id) return;
      tick_ = *tick;
      tick_seen_ = now;
    } else if (const auto* transition = SampleOf<wire::Transition>(input)) {
      if (transition->run_id() != spec().run_id) return;
      if (spec().mode == RunMode::kAsync) transitions_.clear();  // async: the newest only
      transitions_[transition->step()] = *transition;
    } else if (const auto* report = SampleOf<wire::EpisodeReport>(input)) {
      finished_ = IsFinalReport(spec(), *report);
      return;
    }
    answer(now, out);
    // The referee announces a stalled step again every retick, which moves
    // the timer on: the re-announcements tell of the stall too.
    if (SampleOf<wire::Tick>(input) != nullptr) notice_stall(now, out);
  }

  void on_timer(Time now, Outbox& out) {
    if (!replica_ || finished_) return;
    answer(now, out);
    notice_stall(now, out);
  }

  Time next_timer() const {
    if (!tick_ || finished_) return kNever;
    Time next = tick_seen_ + kStallNotice;
    if (spec().mode == RunMode::kAsync) next = std::min(next, tick_seen_ + config_.staleness_wait);
    return next;
  }

  bool finished() const { return finished_; }
  const RunSpec* spec_or_null() const { return gate_.spec(); }
  const std::vector<double>& round_trips() const { return round_trips_us_; }

 private:
  const RunSpec& spec() const { return *gate_.spec(); }

  void begin(const RunSpec& spec) {
    if (config_.agent >= spec.game->num_agents()) {
      throw UsageError("--agent " + std::to_string(config_.agent) + ": game '" + spec.game->name() + "' has " +
                       std::to_string(spec.game->num_agents()) + " agents");
    }
    replica_.emplace(spec);
    params_.emplace(spec);
    map_.emplace(spec);
    layout_.emplace(spec);
  }

  // The table this step reads: lockstep needs exactly version `step`.
  bool ready_for(std::uint64_t step) const {
    return spec().mode == RunMode::kLockstep ? replica_->at_version(step) : replica_->complete();
  }

  // Async: the store's table holds the agents' updates up to max_staleness
  // steps back (its shards' agent_steps: what bounds the dummy work the table
  // may lack, since the walkers' batches queue at the store with the agents'),
  // and the agent's own table holds every own update before the step: the
  // store's shards say so, or, once they have said so once, the replica holds
  // them itself (apply_own) and the last step answered is reinforced. Or the
  // bounded wait for all that is over.
  bool fresh_enough(const wire::Tick& tick, Time now) {
    if (spec().mode != RunMode::kAsync) return true;
    if (now - tick_seen_ >= config_.staleness_wait) return true;
    const auto lag = static_cast<std::uint64_t>(config_.max_staleness);
    const std::uint64_t need = tick.step() > lag ? tick.step() - lag : 0;
    const std::uint64_t held = replica_->agent_steps();
    if (held < need) return false;
    if (held >= tick.step()) {
      own_tracked_ = true;
      return true;
    }
    return own_tracked_ && !unreinforced_;
  }

  void notice_stall(Time now, Outbox& out) {
    if (tick_ && stall_.due(tick_->step(), AsTimePoint(now))) {
      out.log("step " + std::to_string(tick_->step()) + ": waiting for the store's table (replica " +
              replica_->describe() + ", " + std::to_string(replica_->refused()) + " shards refused)");
    }
  }

  // The transition first: its reinforcement is what a Tick of the next step
  // is answered ahead with.
  void answer(Time now, Outbox& out) {
    answer_transition(now, out);
    answer_tick(now, out);
  }

  void answer_tick(Time now, Outbox& out) {
    if (!tick_ || !fresh_enough(*tick_, now)) return;
    int chosen = 0;
    if (ready_for(tick_->step())) {
      chosen = RealAction(spec(), replica_->table(), tick_->step(), tick_->old_state(), config_.agent);
    } else if (answers_ahead()) {
      chosen = RealActionAhead(spec(), replica_->table(), *layout_,
                               params_->at(reinforced_->tick.episode()), reinforced_->tick,
                               reinforced_->update, *tick_, config_.agent);
    } else {
      return;
    }
    wire::AgentAction action;
    action.agent(static_cast<std::uint32_t>(config_.agent));
    action.run_id(spec().run_id);
    action.step(tick_->step());
    action.action(static_cast<std::uint8_t>(chosen));
    out.publish(std::move(action));
    sent_at_ = now;
    sent_step_ = tick_->step();
    if (spec().mode == RunMode::kAsync) unreinforced_ = tick_->step();
    answered_ = *tick_;
    tick_.reset();
  }

  // Lockstep, the replica still at version t: Tick(t + 1) is answered from it
  // and the agent's reinforcement of step t, made on that version.
  bool answers_ahead() const {
    return spec().mode == RunMode::kLockstep && reinforced_ && reinforced_->tick.step() + 1 == tick_->step() &&
           replica_->at_version(reinforced_->tick.step());
  }

  // Lockstep: the held Transition of the replica's version, if any, is
  // reinforced; older ones are dropped (their step is applied). Two steps may
  // be out unapplied (referee_machine.cpp), so a restarted agent may hold both.
  void answer_transition(Time now, Outbox& out) {
    if (transitions_.empty() || !replica_->complete()) return;
    if (spec().mode == RunMode::kAsync) {
      reinforce(now, transitions_.begin()->second, out);
      transitions_.clear();
      return;
    }
    const std::uint64_t version = replica_->min_version();
    transitions_.erase(transitions_.begin(), transitions_.lower_bound(version));
    const auto held = transitions_.find(version);
    if (held == transitions_.end() || !ready_for(version)) return;
    const wire::Transition transition = held->second;
    transitions_.erase(held);
    reinforce(now, transition, out);
  }

  void reinforce(Time now, const wire::Transition& t, Outbox& out) {
    const ActorMove move = FromTransition(spec(), t);
    if (sent_step_ == t.step()) {
      round_trips_us_.push_back(std::chrono::duration<double, std::micro>(now - sent_at_).count());
    }
    wire::ReinforcementBatch batch;
    batch.source("agent-" + std::to_string(config_.agent));
    batch.role(wire::SOURCE_ROLE_AGENT);
    batch.agent(static_cast<std::uint32_t>(config_.agent));
    batch.incarnation(config_.incarnation);
    batch.run_id(spec().run_id);
    batch.game_hash(spec().game_hash);
    batch.step(t.step());
    batch.batch(batches_++);
    const PendingUpdate update =
        RealUpdate(spec(), replica_->table(), params_->at(t.episode()), move, config_.agent);
    if (answered_ && answered_->step() == t.step()) reinforced_ = Reinforced{*answered_, update};
    batch.partition(static_cast<std::uint32_t>(map_->owner(static_cast<std::uint32_t>(update.automaton))));
    batch.reinforcements().push_back(ToWire(update));
    out.publish(std::move(batch));
    if (spec().mode == RunMode::kAsync) {
      replica_->apply_own(config_.agent, t.step(), update);
      if (unreinforced_ && t.step() >= *unreinforced_) unreinforced_.reset();
    }
  }

  AgentConfig config_;
  SpecGate gate_;
  std::optional<TableReplica> replica_;
  std::optional<EpisodeParams> params_;
  std::optional<PartitionMap> map_;
  std::optional<DummyLayout> layout_;
  std::optional<wire::Tick> tick_;
  std::optional<wire::Tick> answered_;  // the last Tick answered
  // The agent's reinforcement of the step of the last Tick it answered, made
  // on that step's version: what the next Tick is answered ahead with.
  struct Reinforced {
    wire::Tick tick;
    PendingUpdate update;
  };
  std::optional<Reinforced> reinforced_;
  std::map<std::uint64_t, wire::Transition> transitions_;  // by step, not yet reinforced
  Time tick_seen_{};
  Time sent_at_{};
  std::uint64_t sent_step_ = ~0ull;
  std::uint64_t batches_ = 0;
  // Async: the replica holds every own update since the store's shards first
  // held all of them; the last step answered and not reinforced.
  bool own_tracked_ = false;
  std::optional<std::uint64_t> unreinforced_;
  StallNotice stall_;
  std::vector<double> round_trips_us_;
  bool finished_ = false;
};

AgentMachine::AgentMachine(AgentConfig config) : impl_(std::make_unique<Impl>(std::move(config))) {}
AgentMachine::~AgentMachine() = default;
void AgentMachine::start(Time, Outbox&) {}
void AgentMachine::on_input(Time now, const Input& input, Outbox& out) {
  ForEachUnfolded(input, [&](const Input& in) { impl_->on_input(now, in, out); });
}
void AgentMachine::on_timer(Time now, Outbox& out) { impl_->on_timer(now, out); }
Time AgentMachine::next_timer() const { return impl_->next_timer(); }
bool AgentMachine::finished() const { return impl_->finished(); }
const RunSpec* AgentMachine::spec() const { return impl_->spec_or_null(); }
const std::vector<double>& AgentMachine::round_trips_us() const { return impl_->round_trips(); }

}  // namespace lamas::protocol
