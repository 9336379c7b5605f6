// File: monitor_view.hpp
// The view model of `lamas monitor` (design section 2: the monitor reads
// reports and stats, writes nothing): the run, its episodes so far, steps per
// second, a sparkline of the reward curve, the store's updates per second and
// rejected updates, and the walkers online. Pure: the command feeds it samples
// with the time they arrived and prints render().
//
//   MonitorView view;
//   view.on_episode(report, now_s);
//   std::cout << view.render(now_s);
#pragma once

#include <cstdint>
#include <deque>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "lamas_wire.h"

namespace lamas::net {

// One character per bucket of `values` (at most `width`), from U+2581 to U+2588.
std::string Sparkline(std::span<const double> values, std::size_t width);

class MonitorView {
 public:
  void on_game_spec(const wire::GameSpec& spec);
  void on_episode(const wire::EpisodeReport& report, double now_s);
  void on_stats(const wire::StoreStats& stats);
  void on_heartbeat(const std::string& walker, double now_s);
  void on_walker_lost(const std::string& walker);

  bool has_data() const { return spec_.has_value() || !rewards_.empty() || stats_.has_value(); }
  int walkers_online(double now_s) const;
  std::optional<double> steps_per_second() const;
  std::string render(double now_s) const;

 private:
  std::optional<wire::GameSpec> spec_;
  std::optional<wire::StoreStats> stats_;
  std::int64_t last_episode_ = -1;
  std::vector<double> rewards_;                   // agent 1's reward per episode
  std::deque<std::pair<double, double>> steps_;   // (arrival s, cumulative steps), last few s
  double total_steps_ = 0;
  std::map<std::string, double> walkers_;         // last heartbeat
};

}  // namespace lamas::net
