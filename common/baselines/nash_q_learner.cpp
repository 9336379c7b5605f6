#include "common/baselines/nash_q_learner.hpp"

#include <utility>

#include "common/automata/entropy.hpp"
#include "common/core/error.hpp"

namespace lamas {
namespace {

constexpr double kStrategyTie = 1e-12;
constexpr double kValueTie = 1e-9;

const Eigen::VectorXd& OwnStrategy(const BimatrixEquilibrium& e, int agent) {
  return agent == 0 ? e.x : e.y;
}

}  // namespace

NashSelection ParseNashSelection(const std::string& name) {
  if (name == "first") return NashSelection::kFirst;
  if (name == "second") return NashSelection::kSecond;
  if (name == "best-expected") return NashSelection::kBestExpected;
  throw ParameterError("nash_selection", "must be first, second or best-expected, not '" + name + "'");
}

BimatrixEquilibrium SelectEquilibrium(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                      NashSelection rule, int self) {
  if (rule == NashSelection::kFirst) return EquilibriumAt(A, B, 0);
  if (rule == NashSelection::kSecond) return EquilibriumAt(A, B, 1);
  const std::vector<BimatrixEquilibrium> all = AllEquilibria(A, B);
  // Own payoff first; an equal own payoff (within kValueTie) goes to the higher
  // payoff of the other agent, then to the earliest.
  const auto key = [self](const BimatrixEquilibrium& e) {
    return self == 0 ? std::pair(e.value1, e.value2) : std::pair(e.value2, e.value1);
  };
  std::size_t best = 0;
  for (std::size_t k = 1; k < all.size(); ++k) {
    const auto [own, other] = key(all[k]);
    const auto [best_own, best_other] = key(all[best]);
    const bool tie = own >= best_own - kValueTie;
    if (own > best_own + kValueTie || (tie && other > best_other + kValueTie)) best = k;
  }
  return all[best];
}

NashQAgent::NashQAgent(const MarkovGame& game, const RunConfig& config, NashSelection rule,
                       std::uint64_t seed, int run, int agent)
    : game_(&game),
      config_(config),
      rule_(rule),
      agent_(agent),
      q_(game, /*joint=*/true, /*layers=*/2),
      explorer_(game, config, seed, run, agent),
      cache_(game.num_states()) {
  if (game.num_agents() != 2) {
    throw UsageError("Nash-Q needs a two-player game; " + game.name() + " has " +
                     std::to_string(game.num_agents()) + " agents");
  }
  ValidateQConfig(config);
}

Eigen::MatrixXd NashQAgent::stage_matrix(int layer, StateId s) const {
  const int rows = game_->num_actions(s, 0);
  const int cols = game_->num_actions(s, 1);
  using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  return Eigen::Map<const RowMajor>(q_.row(layer, s).data(), rows, cols);
}

const BimatrixEquilibrium& NashQAgent::equilibrium(StateId s) const {
  LAMAS_CHECK(!game_->is_terminal(s), "no stage game in a terminal state");
  if (!cache_[s])
    cache_[s] = SelectEquilibrium(stage_matrix(0, s), stage_matrix(1, s), rule_, agent_);
  return *cache_[s];
}

double NashQAgent::q(int layer, StateId s, int a1, int a2) const {
  return q_.at(layer, s, a1 * game_->num_actions(s, 1) + a2);
}

int NashQAgent::choose(StateId s, std::uint64_t step) {
  return explorer_.choose(s, step, [&] { return greedy_action(s); });
}

void NashQAgent::observe(const StepView& view) {
  double future[2] = {0.0, 0.0};
  if (!view.ended) {
    const BimatrixEquilibrium& e = equilibrium(view.outcome->next);
    future[0] = e.value1;
    future[1] = e.value2;
  }
  const int k = JointIndex(*game_, view.state, view.joint);
  const double alpha = LearningRate(config_, q_.bump_count(view.state, k));
  for (int j = 0; j < 2; ++j) {
    double& q = q_.at(j, view.state, k);
    q = (1.0 - alpha) * q + alpha * (view.outcome->reward[j] + config_.gamma * future[j]);
  }
  updates_ += 2;
  cache_[view.state].reset();
}

int NashQAgent::greedy_action(StateId s) const {
  const Eigen::VectorXd& p = OwnStrategy(equilibrium(s), agent_);
  return ArgmaxLowest({p.data(), static_cast<std::size_t>(p.size())}, kStrategyTie);
}

double NashQAgent::policy_entropy(StateId s) const {
  const Eigen::VectorXd& p = OwnStrategy(equilibrium(s), agent_);
  return EntropyBits({p.data(), static_cast<std::size_t>(p.size())});
}

std::unique_ptr<Learner> MakeNashQLearner(GamePtr game, const RunConfig& config, std::uint64_t seed,
                                          int run) {
  const NashSelection rule = ParseNashSelection(config.nash_selection);
  std::vector<std::unique_ptr<AgentRule>> agents;
  for (int i = 0; i < game->num_agents(); ++i) {
    agents.push_back(std::make_unique<NashQAgent>(*game, config, rule, seed, run, i));
  }
  return std::make_unique<PerAgentLearner>(std::move(game), config, seed, run, std::move(agents));
}

}  // namespace lamas
