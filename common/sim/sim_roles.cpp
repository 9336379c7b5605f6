#include "common/sim/sim_roles.hpp"

#include "common/protocol/table_replica.hpp"

namespace lamas::sim {

void MonitorSink::on_input(Time, const protocol::Input& input, protocol::Outbox&) {
  const auto* delivery = std::get_if<protocol::Delivery>(&input);
  if (delivery == nullptr) return;
  if (const auto* report = std::get_if<wire::EpisodeReport>(delivery->payload)) on_report_(*report);
}

RogueNode::RogueNode(const protocol::RunSpec& run, const ProbabilityTable& table, SimRng rng, Time period,
                     std::function<bool()> active)
    : other_(run), table_(&table), rng_(rng), period_(period), active_(std::move(active)) {
  other_.run_id = run.run_id ^ 0x5a5a5a5a5a5aull;
  other_.game_hash = std::string(64, 'e');
}

void RogueNode::start(Time now, protocol::Outbox&) { next_ = now + rng_.between(Time(0), 2 * period_); }

void RogueNode::on_timer(Time now, protocol::Outbox& out) {
  if (!active_()) {
    next_ = kNever;
    return;
  }
  out.publish(sample());
  ++sent_;
  next_ = now + rng_.between(period_ / 4, 2 * period_);
}

protocol::Payload RogueNode::sample() {
  const auto n = static_cast<std::uint32_t>(table_->num_automata());
  switch (rng_.below(3)) {
    case 0: {
      // Under an honest walker's name, with plausible updates.
      wire::ReinforcementBatch batch;
      batch.source("walker-0");
      batch.role(wire::SOURCE_ROLE_WALKER);
      batch.incarnation(rng_.next());
      batch.run_id(other_.run_id);
      batch.game_hash(other_.game_hash);
      batch.step(rng_.below(1000));
      batch.batch(rng_.below(1000));
      for (int k = 0; k < 8; ++k) {
        wire::Reinforcement r;
        r.automaton(static_cast<std::uint32_t>(rng_.below(n)));
        r.action(static_cast<std::uint8_t>(rng_.below(static_cast<std::uint64_t>(table_->num_actions(r.automaton())))));
        r.beta(rng_.uniform());
        batch.reinforcements().push_back(r);
      }
      return batch;
    }
    case 1: {
      wire::Tick tick;
      tick.run_id(other_.run_id);
      tick.step(1 + rng_.below(1000));
      tick.old_state(0);
      tick.dummies_act(true);
      if (rng_.chance(0.5)) return tick;
      // The same Tick inside another run's Transition (wire version 6).
      wire::Transition transition;
      transition.run_id(other_.run_id);
      transition.step(tick.step() - 1);
      transition.next_tick().push_back(tick);
      return transition;
    }
    default:
      return protocol::MakeShard(other_, *table_, 0, 1 + rng_.below(1000), 0);
  }
}

}  // namespace lamas::sim
