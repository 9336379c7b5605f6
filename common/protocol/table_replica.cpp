#include "common/protocol/table_replica.hpp"

#include <optional>

#include <cmath>

#include "common/core/error.hpp"
#include "common/protocol/shard_view.hpp"

namespace lamas::protocol {

std::uint32_t NumShards(const RunSpec& spec) {
  return ShardCount(spec.total_automata, spec.shard_size);
}

wire::AutomatonShard MakeShard(const RunSpec& spec, const ProbabilityTable& table,
                               std::uint32_t shard, std::uint64_t version, std::uint64_t agent_steps) {
  const ShardRange range = RangeOfShard(shard, spec.total_automata, spec.shard_size);
  wire::AutomatonShard out;
  out.shard(shard);
  out.run_id(spec.run_id);
  out.game_hash(spec.game_hash);
  out.version(version);
  out.agent_steps(agent_steps);
  out.first_automaton(range.first);
  out.count(range.count);
  out.shard_count(NumShards(spec));
  const auto first = static_cast<AutomatonId>(range.first);
  const auto end = first + static_cast<AutomatonId>(range.count);
  std::vector<std::uint8_t>& actions = out.num_actions();
  actions.reserve(range.count);
  for (AutomatonId id = first; id < end; ++id) {
    actions.push_back(static_cast<std::uint8_t>(table.num_actions(id)));
  }
  const auto offsets = table.offsets();
  const auto values = table.values();
  out.probabilities().assign(values.begin() + offsets[first], values.begin() + offsets[end]);
  return out;
}

TableReplica::TableReplica(const RunSpec& spec)
    : spec_(&spec),
      table_(*spec.game),
      versions_(NumShards(spec), 0),
      received_(NumShards(spec), 0),
      missing_(NumShards(spec)),
      agent_next_(static_cast<std::size_t>(NumShards(spec)) *
                      static_cast<std::size_t>(spec.game->num_agents()),
                  0),
      staging_(spec.mode == RunMode::kLockstep && spec.partitions > 1) {
  if (staging_) staged_.resize(NumShards(spec));
}

bool TableReplica::valid(const wire::AutomatonShard& shard, const ShardView& view) const {
  if (shard.run_id() != spec_->run_id || shard.game_hash() != spec_->game_hash) return false;
  if (shard.shard() >= versions_.size() || shard.shard_count() != versions_.size()) return false;
  if (!shard.agent_next_steps().empty() &&
      shard.agent_next_steps().size() != static_cast<std::size_t>(table_.num_agents())) {
    return false;
  }
  const ShardRange range =
      RangeOfShard(shard.shard(), spec_->total_automata, spec_->shard_size);
  if (view.first() != range.first || view.count() != range.count) return false;
  for (std::uint32_t a = range.first; a < range.first + range.count; ++a) {
    const auto p = view.probabilities(a);
    if (static_cast<int>(p.size()) != table_.num_actions(static_cast<AutomatonId>(a))) return false;
    double sum = 0.0;
    for (double v : p) {
      if (!std::isfinite(v) || v < 0.0 || v > 1.0) return false;
      sum += v;
    }
    if (std::abs(sum - 1.0) > 1e-9) return false;
  }
  return true;
}

bool TableReplica::apply(const wire::AutomatonShard& shard) {
  std::optional<ShardView> checked;
  try {
    checked.emplace(shard);
  } catch (const UsageError&) {
    ++refused_;
    return false;
  }
  const ShardView& view = *checked;
  if (!valid(shard, view)) {
    ++refused_;
    return false;
  }
  const std::uint32_t s = shard.shard();
  if (received_[s] && shard.version() < versions_[s]) return true;  // an older copy
  if (staging_ && complete() && shard.version() > min_version()) {
    if (!staged_[s] || staged_[s]->version() < shard.version()) staged_[s] = shard;
    advance();
    return true;
  }
  write(view, shard);
  if (staging_) advance();
  return true;
}

void TableReplica::write(const ShardView& view, const wire::AutomatonShard& shard) {
  const std::uint32_t s = shard.shard();
  for (std::uint32_t a = view.first(); a < view.first() + view.count(); ++a) {
    table_.assign(static_cast<AutomatonId>(a), view.probabilities(a));
  }
  if (!received_[s]) {
    received_[s] = 1;
    --missing_;
  }
  versions_[s] = shard.version();
  agent_steps_ = std::max<std::uint64_t>(agent_steps_, shard.agent_steps());
  const auto n = static_cast<std::size_t>(table_.num_agents());
  const std::vector<std::uint64_t>& next = shard.agent_next_steps();
  for (std::size_t i = 0; i < n; ++i) agent_next_[s * n + i] = next.empty() ? 0 : next[i];
  if (!own_.empty()) reapply_own(view.first(), view.first() + view.count());
}

void TableReplica::apply_own(int agent, std::uint64_t step, const PendingUpdate& update) {
  LAMAS_CHECK(agent >= 0 && agent < table_.num_agents() && update.automaton >= 0 &&
                  update.automaton < table_.num_automata(),
              "an own update of a real agent and an automaton of the table");
  table_.update(update.automaton, update.action, update.beta, spec_->params().scheme);
  own_.push_back({agent, step, update});
  if (own_.size() > kMaxOwnUpdates) own_.pop_front();
}

void TableReplica::reapply_own(std::uint32_t first, std::uint32_t end) {
  const auto n = static_cast<std::size_t>(table_.num_agents());
  const auto in_range = [&](const OwnUpdate& u) {
    return static_cast<std::uint32_t>(u.update.automaton) >= first &&
           static_cast<std::uint32_t>(u.update.automaton) < end;
  };
  std::erase_if(own_, [&](const OwnUpdate& u) {
    const std::size_t shard = static_cast<std::size_t>(u.update.automaton) / spec_->shard_size;
    return in_range(u) && agent_next_[shard * n + static_cast<std::size_t>(u.agent)] > u.step;
  });
  for (const OwnUpdate& u : own_) {
    if (in_range(u))
      table_.update(u.update.automaton, u.update.action, u.update.beta, spec_->params().scheme);
  }
}

void TableReplica::advance() {
  if (!complete()) return;
  std::uint64_t target = kFinalVersion;
  for (std::uint32_t s = 0; s < versions_.size(); ++s) {
    target = std::min(target, staged_[s] ? staged_[s]->version() : versions_[s]);
  }
  if (target <= min_version()) return;
  for (auto& staged : staged_) {
    if (!staged || staged->version() > target) continue;
    write(ShardView(*staged), *staged);
    staged.reset();
  }
}

std::string TableReplica::describe() const {
  return complete() ? "at version " + std::to_string(min_version()) : "incomplete";
}

bool TableReplica::at_version(std::uint64_t version) const {
  if (!complete()) return false;
  for (std::uint64_t v : versions_) {
    if (v != version) return false;
  }
  return true;
}

std::uint64_t TableReplica::min_version() const {
  if (!complete()) return 0;
  std::uint64_t low = kFinalVersion;
  for (std::uint64_t v : versions_) low = std::min(low, v);
  return low;
}

}  // namespace lamas::protocol
