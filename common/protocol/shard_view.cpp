#include "common/protocol/shard_view.hpp"

#include <algorithm>
#include <string>

#include "common/core/error.hpp"

namespace lamas::protocol {

std::uint32_t ShardCount(std::uint32_t total, std::uint32_t shard_size) {
  LAMAS_CHECK(shard_size > 0, "positive shard size");
  return total / shard_size + (total % shard_size != 0 ? 1 : 0);
}

std::uint32_t ShardSizeFor(int max_actions) {
  LAMAS_CHECK(max_actions >= 1, "an automaton has at least one action");
  const std::uint64_t per_automaton = ShardPayloadBytes(1, static_cast<std::uint64_t>(max_actions));
  return static_cast<std::uint32_t>(
      std::max<std::uint64_t>(1, kDatagramBudgetBytes / per_automaton));
}

ShardRange RangeOfShard(std::uint32_t shard, std::uint32_t total, std::uint32_t shard_size) {
  LAMAS_CHECK(shard < ShardCount(total, shard_size), "shard index within the table");
  const std::uint32_t first = shard * shard_size;
  return ShardRange{first, std::min(shard_size, total - first)};
}

ShardView::ShardView(const wire::AutomatonShard& shard)
    : shard_(&shard), first_(shard.first_automaton()), count_(shard.count()), values_(shard.probabilities().data()) {
  const auto fail = [&](const std::string& what) {
    throw UsageError("malformed automaton shard " + std::to_string(shard.shard()) + ": " + what);
  };
  const auto& actions = shard.num_actions();
  if (shard.count() == 0 || actions.size() != shard.count()) {
    fail("count " + std::to_string(shard.count()) + " but " + std::to_string(actions.size()) +
         " num_actions entries");
  }
  offsets_.reserve(actions.size() + 1);
  offsets_.push_back(0);
  for (const std::uint8_t r : actions) {
    if (r == 0) fail("an automaton with 0 actions");
    offsets_.push_back(offsets_.back() + r);
  }
  if (offsets_.back() != shard.probabilities().size()) {
    fail(std::to_string(shard.probabilities().size()) + " probabilities, layout needs " +
         std::to_string(offsets_.back()));
  }
}

std::span<const double> ShardView::probabilities(std::uint32_t automaton) const {
  LAMAS_CHECK(holds(automaton), "automaton within the shard");
  const std::uint32_t k = automaton - first_;
  return std::span<const double>(values_ + offsets_[k], offsets_[k + 1] - offsets_[k]);
}

}  // namespace lamas::protocol
