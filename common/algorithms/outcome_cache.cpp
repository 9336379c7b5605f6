#include "common/algorithms/outcome_cache.hpp"

#include "common/automata/reinforcement.hpp"
#include "common/core/error.hpp"

namespace lamas {

std::optional<OutcomeCache> OutcomeCache::Build(const MarkovGame& game) {
  if (CountStateActionTuples(game) > kMaxEntries) return std::nullopt;
  OutcomeCache cache;
  const int n = game.num_agents();
  cache.num_agents_ = n;
  cache.first_entry_.assign(game.num_states(), -1);
  cache.stride_.assign(static_cast<std::size_t>(game.num_states()) * n, 0);
  std::vector<RewardBounds> bounds;
  for (int i = 0; i < n; ++i) bounds.push_back(game.reward_bounds(i));
  std::vector<Outcome> all;
  std::int32_t entries = 0;
  for (const StateId s : NonTerminalStates(game)) {
    cache.first_entry_[s] = entries;
    std::int32_t weight = 1;
    for (int i = n - 1; i >= 0; --i) {  // agent 0 slowest, as ForEachJointAction
      cache.stride_[static_cast<std::size_t>(s) * n + i] = weight;
      weight *= game.num_actions(s, i);
    }
    ForEachJointAction(game, s, [&](std::span<const int> joint) {
      LAMAS_CHECK(cache.entry(s, joint.data()) == entries, "joint actions in lexicographic order");
      game.outcomes(s, joint, all);
      LAMAS_CHECK(!all.empty(), "a non-terminal state has no outcome");
      cache.first_outcome_.push_back(static_cast<std::int32_t>(cache.outcomes_.size()));
      cache.only_.push_back(all.size() == 1 ? static_cast<std::int32_t>(cache.outcomes_.size())
                                            : -1);
      for (const Outcome& o : all) {
        cache.outcomes_.push_back(o);
        for (int i = 0; i < n; ++i) cache.normalized_.push_back(NormalizeReward(o.reward[i], bounds[i]));
      }
      ++entries;
    });
  }
  cache.first_outcome_.push_back(static_cast<std::int32_t>(cache.outcomes_.size()));
  return cache;
}

}  // namespace lamas
