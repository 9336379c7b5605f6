// File: checkpoint_testing.hpp
// Shared by the persistence tests and checkpoint_bench: a scratch directory
// removed on scope exit, a table moved away from uniform by deterministic
// S-model updates (so a restore that silently kept the uniform start is caught),
// and a checkpoint of it with a run position filled in.
//
// Example:
//   ScratchDir dir("ckpt");
//   ProbabilityTable table = LearnedTable(*MakeGG1(), /*updates=*/500, /*seed=*/7);
//   WriteCheckpointAtomically(dir.file("store.ckpt"), SampleCheckpoint(table, "hash", 3));
#pragma once

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "common/automata/probability_table.hpp"
#include "common/core/counter_rng.hpp"
#include "common/persistence/checkpoint_table.hpp"

namespace lamas::testing {

class ScratchDir {
 public:
  explicit ScratchDir(const std::string& tag) {
    std::string pattern =
        (std::filesystem::temp_directory_path() / ("lamas-" + tag + "-XXXXXX")).string();
    path_ = ::mkdtemp(pattern.data());
    if (path_.empty()) std::abort();
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  const std::string& path() const { return path_; }
  std::string file(const std::string& name) const { return path_ + "/" + name; }

 private:
  std::string path_;
};

inline ProbabilityTable LearnedTable(const MarkovGame& game, int updates, std::uint64_t seed) {
  ProbabilityTable table(game);
  const CounterRng rng(seed, 0);
  const LinearScheme scheme = LinearScheme::RewardInaction(0.1);
  for (int t = 0; t < updates; ++t) {
    const auto id = static_cast<AutomatonId>(
        rng.below(table.num_automata(), t, Stream::kBaseline, 0, 0));
    const int action =
        static_cast<int>(rng.below(table.num_actions(id), t, Stream::kBaseline, 1, 0));
    table.update(id, action, rng.uniform(t, Stream::kBaseline, 2, 0), scheme);
  }
  return table;
}

// A checkpoint of `table` at lockstep step `step`, with every run-position field set.
inline proto::StoreCheckpoint SampleCheckpoint(const ProbabilityTable& table,
                                               const std::string& game_hash, std::uint64_t step) {
  proto::StoreCheckpoint ckpt = CheckpointFromTable(table, game_hash);
  ckpt.set_run_id(0x5eed);
  ckpt.set_algorithm("proposed");
  ckpt.set_seed(1);
  ckpt.set_version(step);
  ckpt.set_step(step);
  ckpt.set_episode(step / 10);
  ckpt.set_episode_step(step % 10);
  ckpt.set_old_state(0);
  ckpt.set_k(1.0);
  ckpt.add_dummy_positions(1);
  (*ckpt.mutable_counters()->mutable_values())["applied"] = 2 * step;
  proto::EpisodeRecord* episode = ckpt.add_episodes();
  episode->set_steps(10);
  episode->add_reward(100.0);
  episode->add_reward(-1.0);
  episode->set_collisions(1);
  episode->set_la_updates(20);
  return ckpt;
}

}  // namespace lamas::testing
