#include "common/protocol/resume_replay.hpp"

#include "common/algorithms/la_learner.hpp"
#include "common/eval/nash_path.hpp"

namespace lamas::protocol {
namespace {

bool SameEpisode(const EpisodeMetrics& a, const EpisodeMetrics& b) {
  return a.steps == b.steps && a.reward == b.reward && a.collisions == b.collisions &&
         a.start_entropy == b.start_entropy && a.general_entropy == b.general_entropy && a.la_updates == b.la_updates;
}

}  // namespace

std::optional<std::vector<std::uint8_t>> ReplayNashJudgement(const RunSpec& spec,
                                                             const std::vector<EpisodeMetrics>& recorded) {
  LaLearner learner(spec.game, spec.config, spec.variant, spec.seed, /*run=*/0);
  NashPathJudge judge(*spec.game);
  std::vector<std::uint8_t> nash;
  nash.reserve(recorded.size());
  for (std::size_t e = 0; e < recorded.size(); ++e) {
    if (!SameEpisode(learner.run_episode(static_cast<int>(e)), recorded[e])) return std::nullopt;
    nash.push_back(judge.follows_greedy(learner) ? 1 : 0);
  }
  return nash;
}

}  // namespace lamas::protocol
