// File: episode_runner.hpp
// The episode loop every baseline shares (design S8, S9). An episode starts at
// game.start_state(), or with StartMode::kRandom at a uniform draw from
// game.random_start_states(); it ends when an outcome has any goal bit set or
// leads to a terminal state, or after config.max_steps steps. The runner owns the
// run's global step counter, the key of every draw (design S7); its own draws use
// the same keys as the LA learner: start state (step, kStartState, 0, 0),
// transition (step, kTransition, 0, -1).
//
// Example:
//   EpisodeRunner runner(game, config, seed, run);
//   EpisodeMetrics m = runner.run(
//       [&](StateId s, std::uint64_t step, std::span<int> joint) { /* fill joint */ },
//       [&](const StepView& t) { /* learn from t */ });
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "common/algorithms/learner.hpp"
#include "common/core/counter_rng.hpp"
#include "common/core/markov_game.hpp"

namespace lamas {

// One joint step as every learner sees it.
struct StepView {
  StateId state = kNoState;
  std::span<const int> joint;
  const Outcome* outcome = nullptr;
  // The episode ended with this step because of a goal or a terminal state (not
  // the step limit): the next state's value is 0 for bootstrapping.
  bool ended = false;
  std::uint64_t step = 0;  // global step counter of this step
};

class EpisodeRunner {
 public:
  EpisodeRunner(GamePtr game, const RunConfig& config, std::uint64_t seed, int run);

  const MarkovGame& game() const { return *game_; }
  std::uint64_t steps_taken() const { return step_; }

  // choose(state, step, joint) fills the joint action; observe(view) follows every
  // step. Returns steps, rewards and collisions; the caller adds the rest.
  template <typename Choose, typename Observe>
  EpisodeMetrics run(Choose&& choose, Observe&& observe) {
    EpisodeMetrics metrics;
    const int n = game_->num_agents();
    std::array<int, kMaxAgents> joint{};
    StateId s = start_state();
    while (metrics.steps < max_steps_ && !game_->is_terminal(s)) {
      choose(s, step_, std::span<int>(joint.data(), n));
      const std::span<const int> played(joint.data(), n);
      const Outcome o = game_->sample(s, played, rng_.uniform(step_, Stream::kTransition, 0, -1));
      ++metrics.steps;
      for (int i = 0; i < n; ++i) metrics.reward[i] += o.reward[i];
      metrics.collisions += o.collision ? 1 : 0;
      const bool ended = o.goal_mask != 0 || game_->is_terminal(o.next);
      observe(StepView{s, played, &o, ended, step_});
      ++step_;
      s = o.next;
      if (ended) break;
    }
    return metrics;
  }

 private:
  StateId start_state() const;

  GamePtr game_;
  int max_steps_;
  bool random_start_;
  CounterRng rng_;
  std::vector<StateId> random_starts_;
  std::uint64_t step_ = 0;
};

}  // namespace lamas
