// File: monitor_view.hpp
// The view model of `lamas monitor` (design section 2: the monitor reads
// reports and stats, writes nothing): the run, its episodes so far and the time
// left, steps per second, a reward sparkline per agent with its scale, whether
// the greedy policy follows a Nash path (from the store's shards), the store's
// updates per second and rejected updates, and the walkers online. Once the
// last episode is reported the run is "finished" and the view shows the final
// figures. Participants seen without any GameSpec readable mean a secure run
// (DDS Security) that this monitor cannot read without --security. Pure: the
// command feeds it samples with the time they arrived and prints render().
//
//   MonitorView view;
//   view.on_episode(report, now_s);
//   std::cout << view.render(now_s);
//   if (view.finished()) ...
#pragma once

#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "common/algorithms/run_config.hpp"
#include "common/net/nash_watch.hpp"
#include "lamas_wire.h"

namespace lamas::net {

// One character per bucket of `values` (at most `width`), from U+2581 to U+2588.
std::string Sparkline(std::span<const double> values, std::size_t width);
// The lowest and highest bucket mean of Sparkline(values, width): what its
// lowest and highest characters stand for.
std::pair<double, double> SparklineScale(std::span<const double> values, std::size_t width);

class MonitorView {
 public:
  void on_game_spec(const wire::GameSpec& spec);
  void on_episode(const wire::EpisodeReport& report, double now_s);
  void on_stats(const wire::StoreStats& stats);
  void on_shard(const wire::AutomatonShard& shard);
  void on_heartbeat(const std::string& walker, double now_s);
  void on_walker_lost(const std::string& walker);
  // Other participants on the domain (any run, readable or not).
  void on_participants(int count) { participants_ = count; }

  bool has_data() const { return spec_.has_value() || !rewards_.empty() || !stats_.empty(); }
  // Participants seen, but no GameSpec: probably a secure run.
  bool unreadable_run() const { return !spec_ && participants_ > 0; }
  // The last episode of the run has been reported.
  bool finished() const;
  std::optional<std::uint64_t> run_id() const;
  int walkers_online(double now_s) const;
  std::optional<double> steps_per_second() const;
  std::string render(double now_s) const;

 private:
  std::optional<double> seconds_left() const;
  void render_rewards(std::ostream& out) const;
  std::string nash_status() const;

  std::optional<wire::GameSpec> spec_;
  std::optional<RunConfig> config_;  // spec_'s, when this build can read it
  std::unique_ptr<NashWatch> nash_;  // spec_'s game and table, when this build can read them
  std::map<std::uint32_t, wire::StoreStats> stats_;  // by store partition
  std::int64_t last_episode_ = -1;
  std::vector<std::vector<double>> rewards_;  // per agent, per episode
  // (arrival s, cumulative steps, episodes reported) over the last few seconds
  struct Progress {
    double at_s;
    double steps;
    double episodes;
  };
  std::deque<Progress> progress_;
  double total_steps_ = 0;
  double first_episode_s_ = -1, last_episode_s_ = -1;
  std::map<std::string, double> walkers_;  // last heartbeat
  int participants_ = 0;
};

}  // namespace lamas::net
