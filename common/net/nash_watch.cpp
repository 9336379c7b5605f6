#include "common/net/nash_watch.hpp"

#include "common/algorithms/la_learner.hpp"
#include "common/eval/nash_path.hpp"

namespace lamas::net {

NashWatch::NashWatch(const wire::GameSpec& spec)
    : spec_(std::make_unique<protocol::RunSpec>(protocol::FromGameSpec(spec, /*expect_game_hash=*/""))),
      replica_(*spec_) {}

void NashWatch::on_shard(const wire::AutomatonShard& shard) { replica_.apply(shard); }

std::optional<NashWatch::Verdict> NashWatch::verdict() const {
  if (!replica_.complete()) return std::nullopt;
  const std::uint64_t version = replica_.min_version();
  if (!verdict_ || verdict_->version != version) {
    verdict_ = Verdict{FollowsNashPath(*spec_->game, GreedyPolicy(*spec_->game, replica_.table())), version};
  }
  return verdict_;
}

}  // namespace lamas::net
