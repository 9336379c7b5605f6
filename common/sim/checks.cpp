#include "common/sim/checks.hpp"

#include <cmath>
#include <cstdio>

namespace lamas::sim {
namespace {

std::string VectorViolation(const ProbabilityTable& table, std::uint32_t id) {
  const auto p = table.probabilities(static_cast<AutomatonId>(id));
  double sum = 0.0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    if (!std::isfinite(p[k]) || p[k] < 0.0 || p[k] > 1.0) {
      return "automaton " + std::to_string(id) + ": probability " + std::to_string(k) + " is " +
             std::to_string(p[k]);
    }
    sum += p[k];
  }
  if (std::fabs(sum - 1.0) > 1e-9) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.17g", sum);
    return "automaton " + std::to_string(id) + ": probabilities sum to " + buf;
  }
  return "";
}

bool SameReport(const wire::EpisodeReport& a, const wire::EpisodeReport& b) {
  return a.steps() == b.steps() && a.rewards() == b.rewards() && a.collisions() == b.collisions() &&
         a.start_entropy() == b.start_entropy() && a.general_entropy() == b.general_entropy() &&
         a.la_updates() == b.la_updates();
}

}  // namespace

std::string TableViolation(const ProbabilityTable& table) {
  for (int id = 0; id < table.num_automata(); ++id) {
    if (std::string why = VectorViolation(table, static_cast<std::uint32_t>(id)); !why.empty()) return why;
  }
  return "";
}

std::string TableViolation(const ProbabilityTable& table, const std::vector<std::uint32_t>& ids) {
  for (std::uint32_t id : ids) {
    if (id >= static_cast<std::uint32_t>(table.num_automata())) continue;
    if (std::string why = VectorViolation(table, id); !why.empty()) return why;
  }
  return "";
}

void BatchLedger::delivered(protocol::WriterId writer, const wire::ReinforcementBatch& batch) {
  if (batch.run_id() != spec_->run_id || batch.game_hash() != spec_->game_hash) return;
  if (!seen_.insert({writer, batch.batch()}).second) return;
  const auto n = static_cast<std::uint32_t>(layout_->num_automata());
  for (const wire::Reinforcement& r : batch.reinforcements()) {
    const bool valid = r.automaton() < n && r.action() < layout_->num_actions(static_cast<AutomatonId>(r.automaton())) &&
                       std::isfinite(r.beta()) && r.beta() >= 0.0 && r.beta() <= 1.0;
    bound_ += valid ? 1 : 0;
  }
}

AssignmentLedger::Held& AssignmentLedger::held(const std::string& id) {
  for (Held& h : walkers_) {
    if (h.id == id) return h;
  }
  walkers_.push_back(Held{id, 0, false, std::vector<std::uint8_t>(static_cast<std::size_t>(spec_->game->num_states()), 0)});
  return walkers_.back();
}

const AssignmentLedger::Held* AssignmentLedger::find(const std::string& id) const {
  for (const Held& h : walkers_) {
    if (h.id == id) return &h;
  }
  return nullptr;
}

void AssignmentLedger::reset(const std::string& id) {
  Held& h = held(id);
  h.epoch = 0;
  h.any = false;
  std::fill(h.states.begin(), h.states.end(), 0);
}

void AssignmentLedger::delivered(const std::string& id, const wire::WalkerAssignment& a) {
  if (a.walker() != id || a.run_id() != spec_->run_id) return;
  Held& h = held(id);
  if (h.any && a.epoch() < h.epoch) return;
  h.any = true;
  h.epoch = a.epoch();
  std::fill(h.states.begin(), h.states.end(), 0);
  for (std::int32_t s : a.dummy_states()) {
    if (s >= 0 && s < static_cast<std::int32_t>(h.states.size())) h.states[static_cast<std::size_t>(s)] = 1;
  }
}

std::string AssignmentLedger::check_batch(const std::string& id, const wire::ReinforcementBatch& batch) const {
  const Held* h = find(id);
  const auto n = static_cast<std::uint32_t>(layout_->num_automata());
  for (const wire::Reinforcement& r : batch.reinforcements()) {
    if (r.automaton() >= n) return "walker " + id + " sent automaton " + std::to_string(r.automaton()) + " (no such automaton)";
    const StateId state = layout_->state_of(static_cast<AutomatonId>(r.automaton()));
    if (h == nullptr || !h->any) {
      return "walker " + id + " sent an update of state " + std::to_string(state) + " before any assignment reached it";
    }
    if (!h->states[static_cast<std::size_t>(state)]) {
      return "walker " + id + " sent an update of state " + std::to_string(state) +
             ", not in its latest assignment (epoch " + std::to_string(h->epoch) + ")";
    }
  }
  return "";
}

void ReportLedger::received(const wire::EpisodeReport& report) {
  if (report.run_id() != run_id_) return;
  const auto e = report.episode();
  if (e >= by_episode_.size()) by_episode_.resize(e + 1);
  auto& kept = by_episode_[e];
  for (const wire::EpisodeReport& r : kept) {
    if (SameReport(r, report)) return;
  }
  kept.push_back(report);
  if (kept.size() > 1 && conflict_.empty()) {
    conflict_ = "episode " + std::to_string(e) + " was reported twice with different metrics (steps " +
                std::to_string(kept[0].steps()) + " and " + std::to_string(report.steps()) + ")";
  }
}

std::string ReportLedger::check(int episodes) const {
  if (!conflict_.empty()) return conflict_;
  if (by_episode_.size() > static_cast<std::size_t>(episodes)) {
    return "episode " + std::to_string(by_episode_.size() - 1) + " reported in a run of " + std::to_string(episodes);
  }
  for (int e = 0; e < episodes; ++e) {
    if (static_cast<std::size_t>(e) >= by_episode_.size() || by_episode_[e].empty()) {
      return "episode " + std::to_string(e) + " never reported";
    }
  }
  return "";
}

std::string MetricsMismatch(const std::vector<EpisodeMetrics>& got, const std::vector<EpisodeMetrics>& want,
                            int num_agents) {
  if (got.size() != want.size()) {
    return std::to_string(got.size()) + " episodes, in process " + std::to_string(want.size());
  }
  for (std::size_t e = 0; e < got.size(); ++e) {
    const EpisodeMetrics& g = got[e];
    const EpisodeMetrics& w = want[e];
    std::string field;
    if (g.steps != w.steps) field = "steps " + std::to_string(g.steps) + " vs " + std::to_string(w.steps);
    for (int i = 0; i < num_agents && field.empty(); ++i) {
      if (g.reward[i] != w.reward[i]) field = "reward of agent " + std::to_string(i);
    }
    if (field.empty() && g.collisions != w.collisions) field = "collisions";
    const auto both = [](double a, double b) {
      char buf[96];
      std::snprintf(buf, sizeof buf, " %.17g vs %.17g", a, b);
      return std::string(buf);
    };
    if (field.empty() && g.start_entropy != w.start_entropy) field = "start entropy" + both(g.start_entropy, w.start_entropy);
    if (field.empty() && g.general_entropy != w.general_entropy) {
      field = "general entropy" + both(g.general_entropy, w.general_entropy);
    }
    if (field.empty() && g.la_updates != w.la_updates) {
      field = "la_updates " + std::to_string(g.la_updates) + " vs " + std::to_string(w.la_updates);
    }
    if (!field.empty()) return "episode " + std::to_string(e) + ": " + field + " differs from the in-process run";
  }
  return "";
}

}  // namespace lamas::sim
