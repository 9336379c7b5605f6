// The real agent (machines.hpp): answers the referee's Tick with its action,
// drawn from the table as it was at the start of the step (lockstep: exactly
// version `step`; async: a table holding the agents' own updates up to
// max_staleness steps back, or whatever it has after staleness_wait), and the
// Transition with its reinforcement.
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
      if (transition->run_id() == spec().run_id) transition_ = *transition;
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
    K_.emplace(spec.config);
    map_.emplace(spec);
  }

  // The table this step reads: lockstep needs exactly version `step`.
  bool ready_for(std::uint64_t step) const {
    return spec().mode == RunMode::kLockstep ? replica_->at_version(step) : replica_->complete();
  }

  // Async: the table holds the agents' updates up to the staleness bound, or
  // the bounded wait for them is over.
  bool fresh_enough(const wire::Tick& tick, Time now) const {
    if (spec().mode != RunMode::kAsync) return true;
    const auto lag = static_cast<std::uint64_t>(config_.max_staleness);
    const std::uint64_t need = tick.step() > lag ? tick.step() - lag : 0;
    return replica_->agent_steps() >= need || now - tick_seen_ >= config_.staleness_wait;
  }

  void notice_stall(Time now, Outbox& out) {
    if (tick_ && stall_.due(tick_->step(), AsTimePoint(now))) {
      out.log("step " + std::to_string(tick_->step()) + ": waiting for the store's table (replica " +
              replica_->describe() + ", " + std::to_string(replica_->refused()) + " shards refused)");
    }
  }

  void answer(Time now, Outbox& out) {
    answer_tick(now, out);
    answer_transition(now, out);
  }

  void answer_tick(Time now, Outbox& out) {
    if (!tick_ || !ready_for(tick_->step()) || !fresh_enough(*tick_, now)) return;
    wire::AgentAction action;
    action.agent(static_cast<std::uint32_t>(config_.agent));
    action.run_id(spec().run_id);
    action.step(tick_->step());
    action.action(static_cast<std::uint8_t>(
        RealAction(spec(), replica_->table(), tick_->step(), tick_->old_state(), config_.agent)));
    out.publish(std::move(action));
    sent_at_ = now;
    sent_step_ = tick_->step();
    tick_.reset();
  }

  void answer_transition(Time now, Outbox& out) {
    if (!transition_ || !ready_for(transition_->step())) return;
    const ActorMove move = FromTransition(spec(), *transition_);
    if (sent_step_ == transition_->step()) {
      round_trips_us_.push_back(std::chrono::duration<double, std::micro>(now - sent_at_).count());
    }
    wire::ReinforcementBatch batch;
    batch.source("agent-" + std::to_string(config_.agent));
    batch.role(wire::SOURCE_ROLE_AGENT);
    batch.agent(static_cast<std::uint32_t>(config_.agent));
    batch.incarnation(config_.incarnation);
    batch.run_id(spec().run_id);
    batch.game_hash(spec().game_hash);
    batch.step(transition_->step());
    batch.batch(batches_++);
    const PendingUpdate update = RealUpdate(spec(), replica_->table(), K_->at(transition_->episode()), move, config_.agent);
    batch.partition(static_cast<std::uint32_t>(map_->owner(static_cast<std::uint32_t>(update.automaton))));
    batch.reinforcements().push_back(ToWire(update));
    out.publish(std::move(batch));
    transition_.reset();
  }

  AgentConfig config_;
  SpecGate gate_;
  std::optional<TableReplica> replica_;
  std::optional<KByEpisode> K_;
  std::optional<PartitionMap> map_;
  std::optional<wire::Tick> tick_;
  std::optional<wire::Transition> transition_;
  Time tick_seen_{};
  Time sent_at_{};
  std::uint64_t sent_step_ = ~0ull;
  std::uint64_t batches_ = 0;
  StallNotice stall_;
  std::vector<double> round_trips_us_;
  bool finished_ = false;
};

AgentMachine::AgentMachine(AgentConfig config) : impl_(std::make_unique<Impl>(std::move(config))) {}
AgentMachine::~AgentMachine() = default;
void AgentMachine::start(Time, Outbox&) {}
void AgentMachine::on_input(Time now, const Input& input, Outbox& out) { impl_->on_input(now, input, out); }
void AgentMachine::on_timer(Time now, Outbox& out) { impl_->on_timer(now, out); }
Time AgentMachine::next_timer() const { return impl_->next_timer(); }
bool AgentMachine::finished() const { return impl_->finished(); }
const RunSpec* AgentMachine::spec() const { return impl_->spec_or_null(); }
const std::vector<double>& AgentMachine::round_trips_us() const { return impl_->round_trips(); }

}  // namespace lamas::protocol
