#include "common/baselines/q_common.hpp"

#include <algorithm>
#include <cmath>

#include "common/core/error.hpp"
#include "common/core/number_text.hpp"

namespace lamas {

void ValidateQConfig(const RunConfig& config) {
  if (!std::isfinite(config.alpha) || config.alpha > 1.0) {
    throw ParameterError("alpha", "must be in (0, 1], or <= 0 for 1/n(s, a); got " + ShortestText(config.alpha));
  }
  if (!(config.gamma >= 0.0 && config.gamma <= 1.0)) throw ParameterError("gamma", "must be in [0, 1], got " + ShortestText(config.gamma));
  if (!std::isfinite(config.epsilon) || config.epsilon > 1.0) {
    throw ParameterError("epsilon", "must be in [0, 1], or < 0 for 1/(1 + n(s)); got " + ShortestText(config.epsilon));
  }
  if (config.max_steps < 1) throw ParameterError("max_steps", "must be >= 1, got " + std::to_string(config.max_steps));
}

double LearningRate(const RunConfig& config, int visits) {
  return config.alpha > 0.0 ? config.alpha : 1.0 / visits;
}

int ArgmaxLowest(std::span<const double> values, double tolerance) {
  LAMAS_CHECK(!values.empty(), "argmax of nothing");
  double best = values[0];
  for (double v : values) best = std::max(best, v);
  for (std::size_t k = 0; k < values.size(); ++k) {
    if (values[k] >= best - tolerance) return static_cast<int>(k);
  }
  return 0;  // unreachable: the maximum is in the list
}

int JointIndex(const MarkovGame& game, StateId s, std::span<const int> joint) {
  int index = 0;
  for (int i = 0; i < game.num_agents(); ++i) {
    const int n = game.num_actions(s, i);
    LAMAS_CHECK(joint[i] >= 0 && joint[i] < n, "joint action out of range");
    index = index * n + joint[i];
  }
  return index;
}

int ActionInJoint(const MarkovGame& game, StateId s, int index, int agent) {
  for (int i = game.num_agents() - 1; i > agent; --i) index /= game.num_actions(s, i);
  return index % game.num_actions(s, agent);
}

QTable::QTable(const MarkovGame& game, bool joint, int layers, int owner) : values_(layers) {
  LAMAS_CHECK(layers >= 1 && owner >= 0 && owner < game.num_agents(), "Q table shape");
  offsets_.reserve(game.num_states() + 1);
  offsets_.push_back(0);
  for (StateId s = 0; s < game.num_states(); ++s) {
    int width = 0;
    if (!game.is_terminal(s)) {
      width = joint ? 1 : game.num_actions(s, owner);
      for (int i = 0; joint && i < game.num_agents(); ++i) width *= game.num_actions(s, i);
    }
    offsets_.push_back(offsets_.back() + width);
  }
  for (auto& layer : values_) layer.assign(offsets_.back(), 0.0);
  counts_.assign(offsets_.back(), 0);
}

void QTable::hash_into(Sha256& sha) const {
  for (const auto& layer : values_) sha.update_doubles(layer);
}

Explorer::Explorer(const MarkovGame& game, const RunConfig& config, std::uint64_t seed, int run,
                   int agent)
    : game_(&game),
      uniform_(config.explore_uniform),
      epsilon_(config.epsilon),
      rng_(seed, static_cast<std::uint64_t>(run)),
      agent_(agent),
      visits_(game.num_states(), 0) {}

}  // namespace lamas
