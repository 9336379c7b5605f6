// File: episode_driver.hpp
// The episode loop of a run (design S8, S9), written once for every runner:
// LaLearner (`lamas train`), the networked referee and the automata store's
// run position (the checkpoint) all advance the same EpisodeDriver, so
// in-process and networked runs cannot drift apart.
//
// An episode starts at the game's start state (or, for `--start random`, a
// start drawn with the global step counter as its key), takes a step at a time
// and ends on a terminal state or after max_steps; then its entropies are read
// from the table as it is after the last step and K grows by K_growth
// (Experiment 9). The global step counter is the randomness key of every draw
// (S7).
//
//   EpisodeDriver driver(game, config, rng);
//   while (!driver.run_over()) {
//     while (!driver.episode_over()) {
//       const ActorMove move = PlayStep(driver.step(), driver.state(), driver.K());
//       driver.record_step(move, updates);
//     }
//     episodes.push_back(driver.finish_episode(table));
//   }
#pragma once

#include <cstdint>
#include <vector>

#include "common/algorithms/la_step.hpp"
#include "common/algorithms/learner.hpp"
#include "common/automata/probability_table.hpp"
#include "common/core/counter_rng.hpp"

namespace lamas {

// Where a run stands between two steps: what a checkpoint keeps of the loop.
struct EpisodePosition {
  std::uint64_t step = 0;   // global step counter: steps taken in the run
  int episode = 0;          // finished episodes
  EpisodeMetrics current;   // the episode in progress (current.steps = its steps so far)
  StateId state = kNoState; // the real agents' state; kNoState: draw the episode's start
};

class EpisodeDriver {
 public:
  // Throws UsageError when max_steps < 1 or a random start is asked of a game without any.
  EpisodeDriver(const MarkovGame& game, const RunConfig& config, const CounterRng& rng);

  std::uint64_t step() const { return position_.step; }
  int episode() const { return position_.episode; }
  int episode_step() const { return position_.current.steps; }
  StateId state() const { return position_.state; }
  // K in force for the current episode: K plus K_growth once per finished episode.
  double K() const { return K_; }
  const EpisodeMetrics& current() const { return position_.current; }
  const EpisodePosition& position() const { return position_; }

  bool run_over() const { return position_.episode >= config_->episodes; }
  // The current episode has ended (a terminal state, or max_steps taken).
  bool episode_over() const;
  // Whether a step that leads to `next` is the episode's last.
  bool last_step_to(StateId next) const;

  // The real agents' step from state() is done: adds its rewards, collision and
  // `la_updates` to the episode and moves to the next state.
  void record_step(const ActorMove& real, std::int64_t la_updates);
  // Ends the episode (episode_over() must hold): records the entropies of
  // `table`, grows K and starts the next episode. Returns the finished one.
  EpisodeMetrics finish_episode(const ProbabilityTable& table);

  // Continues from a checkpoint's position (K recomputed from the episode).
  void restore(const EpisodePosition& position);

 private:
  StateId start_state() const;

  const MarkovGame* game_;
  const RunConfig* config_;
  const CounterRng* rng_;
  std::vector<StateId> random_starts_;
  EpisodePosition position_;
  double K_;
};

// K of episode `episode`: K plus K_growth once per finished episode, with the
// same floating-point additions as an EpisodeDriver that played them.
double KOfEpisode(const RunConfig& config, int episode);

// KOfEpisode for a role that asks episode after episode (the agents, the
// walkers): incremental while the episodes grow.
class KByEpisode {
 public:
  explicit KByEpisode(const RunConfig& config) : K0_(config.K), growth_(config.K_growth), value_(config.K) {}
  double at(std::uint64_t episode) {
    if (episode < episode_) {
      episode_ = 0;
      value_ = K0_;
    }
    for (; episode_ < episode; ++episode_) value_ += growth_;
    return value_;
  }

 private:
  double K0_;
  double growth_;
  std::uint64_t episode_ = 0;
  double value_;
};

}  // namespace lamas
