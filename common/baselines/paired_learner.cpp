#include "common/baselines/paired_learner.hpp"

#include "common/baselines/nash_bargaining_learner.hpp"
#include "common/baselines/nash_q_learner.hpp"
#include "common/baselines/single_q_learner.hpp"
#include "common/core/error.hpp"

namespace lamas {

std::unique_ptr<AgentRule> MakeAgentRule(const std::string& name, const MarkovGame& game,
                                         const RunConfig& config, std::uint64_t seed, int run,
                                         int agent) {
  const auto nash = [&](NashSelection rule) {
    return std::make_unique<NashQAgent>(game, config, rule, seed, run, agent);
  };
  if (name == "nash-q") return nash(ParseNashSelection(config.nash_selection));
  if (name == "nash-q-first") return nash(NashSelection::kFirst);
  if (name == "nash-q-second") return nash(NashSelection::kSecond);
  if (name == "nash-q-best") return nash(NashSelection::kBestExpected);
  if (name == "nash-bargaining") {
    return std::make_unique<NashBargainingAgent>(game, config, seed, run, agent);
  }
  if (name == "single-q") return std::make_unique<SingleQAgent>(game, config, seed, run, agent);
  throw UsageError(
      "unknown per-agent algorithm '" + name +
      "' (nash-q, nash-q-first, nash-q-second, nash-q-best, nash-bargaining, single-q)");
}

std::unique_ptr<Learner> MakePairedLearner(GamePtr game, const RunConfig& config,
                                           std::uint64_t seed, int run,
                                           const std::string& agent1_algo,
                                           const std::string& agent2_algo) {
  if (game->num_agents() != 2) {
    throw UsageError("a paired run needs a two-player game; " + game->name() + " has " +
                     std::to_string(game->num_agents()) + " agents");
  }
  std::vector<std::unique_ptr<AgentRule>> agents;
  agents.push_back(MakeAgentRule(agent1_algo, *game, config, seed, run, 0));
  agents.push_back(MakeAgentRule(agent2_algo, *game, config, seed, run, 1));
  return std::make_unique<PerAgentLearner>(std::move(game), config, seed, run, std::move(agents));
}

}  // namespace lamas
