#include "common/net/role_metrics.hpp"

#include <prometheus/counter.h>
#include <prometheus/gauge.h>
#include <prometheus/histogram.h>
#include <prometheus/registry.h>

#include <string>

#include "common/protocol/store_core.hpp"

namespace lamas::net {
namespace {

using protocol::Payload;

// A counter follows a count kept elsewhere (it never goes back).
void AdvanceTo(prometheus::Counter& counter, double value) {
  if (value > counter.Value()) counter.Increment(value - counter.Value());
}

prometheus::Counter& AddCounter(prometheus::Registry& registry, const std::string& name, const std::string& help,
                                const prometheus::Labels& labels = {}) {
  return prometheus::BuildCounter().Name(name).Help(help).Register(registry).Add(labels);
}

prometheus::Gauge& AddGauge(prometheus::Registry& registry, const std::string& name, const std::string& help) {
  return prometheus::BuildGauge().Name(name).Help(help).Register(registry).Add({});
}

// Seconds from 50 us to 10 s, about three buckets a decade.
prometheus::Histogram& AddSecondsHistogram(prometheus::Registry& registry, const std::string& name,
                                           const std::string& help) {
  return prometheus::BuildHistogram().Name(name).Help(help).Register(registry).Add(
      {}, prometheus::Histogram::BucketBoundaries{5e-5, 1e-4, 2.5e-4, 5e-4, 1e-3, 2.5e-3, 5e-3, 1e-2, 2.5e-2, 5e-2,
                                                  0.1, 0.25, 0.5, 1, 2.5, 5, 10});
}

}  // namespace

StoreMetrics::StoreMetrics(prometheus::Registry& registry, const protocol::StoreMachine& store)
    : store_(store),
      version_(AddGauge(registry, "lamas_store_table_version", "the probability table's version")),
      walkers_(AddGauge(registry, "lamas_walkers_live", "walkers the store assigns dummy groups to")),
      checkpoint_(AddSecondsHistogram(registry, "lamas_checkpoint_write_seconds",
                                      "time to write one checkpoint (episode log and checkpoint file)")) {
  auto& rejected = prometheus::BuildCounter()
                       .Name("lamas_store_updates_rejected_total")
                       .Help("reinforcements or batches the store refused, by reason")
                       .Register(registry);
  for (const protocol::CounterField& field : protocol::CounterFields()) {
    const std::string name = field.name;
    if (field.rejection) {
      counters_.push_back(&rejected.Add({{"reason", name}}));
    } else if (name == "applied") {
      counters_.push_back(&AddCounter(registry, "lamas_store_updates_applied_total",
                                      "reinforcements applied to the probability table"));
    } else if (name == "batches") {
      counters_.push_back(&AddCounter(registry, "lamas_store_batches_total", "reinforcement batches received"));
    } else {
      counters_.push_back(&AddCounter(registry, "lamas_store_" + name + "_total", "the store's " + name + " counter"));
    }
  }
}

void StoreMetrics::observe(const Payload& published) {
  const auto* stats = std::get_if<wire::StoreStats>(&published);
  if (stats == nullptr) return;
  const protocol::StoreCounters counters = protocol::CountersFromStats(*stats);
  const auto& fields = protocol::CounterFields();
  for (std::size_t i = 0; i < fields.size(); ++i) {
    AdvanceTo(*counters_[i], static_cast<double>(counters.*fields[i].member));
  }
  version_.Set(static_cast<double>(stats->version()));
  walkers_.Set(static_cast<double>(store_.walkers_live()));
}

void StoreMetrics::observe_checkpoint(double seconds) { checkpoint_.Observe(seconds); }

RefereeMetrics::RefereeMetrics(prometheus::Registry& registry)
    : steps_(AddCounter(registry, "lamas_referee_steps_total", "steps of the run played (transitions published)")),
      episodes_(AddCounter(registry, "lamas_referee_episodes_total", "episodes of the run finished")) {}

void RefereeMetrics::observe(const Payload& published) {
  if (const auto* t = std::get_if<wire::Transition>(&published)) AdvanceTo(steps_, static_cast<double>(t->step() + 1));
  if (const auto* r = std::get_if<wire::EpisodeReport>(&published)) {
    AdvanceTo(episodes_, static_cast<double>(r->episode()) + 1);
  }
}

AgentMetrics::AgentMetrics(prometheus::Registry& registry, const protocol::AgentMachine& agent)
    : agent_(agent),
      round_trip_(AddSecondsHistogram(registry, "lamas_agent_round_trip_seconds",
                                      "from this agent's action to the referee's transition")) {}

void AgentMetrics::observe(const Payload&) {
  const std::vector<double>& trips = agent_.round_trips_us();
  for (; seen_ < trips.size(); ++seen_) round_trip_.Observe(trips[seen_] * 1e-6);
}

WalkerMetrics::WalkerMetrics(prometheus::Registry& registry, const protocol::WalkerMachine& walker)
    : walker_(walker),
      sent_(AddCounter(registry, "lamas_walker_reinforcements_sent_total", "reinforcements this walker sent")),
      off_home_(AddCounter(registry, "lamas_walker_reinforcements_off_home_total",
                           "of them, sent to a store partition other than the one it sends most to")) {}

void WalkerMetrics::observe(const Payload&) {
  AdvanceTo(sent_, static_cast<double>(walker_.reinforcements_sent()));
  AdvanceTo(off_home_, static_cast<double>(walker_.reinforcements_off_home()));
}

}  // namespace lamas::net
