#include "common/net/monitor_view.hpp"

#include <algorithm>
#include <cstdio>
#include <sstream>

#include "common/core/error.hpp"
#include "common/protocol/store_core.hpp"

namespace lamas::protocol {}
namespace lamas::net {
using namespace lamas::protocol;  // NOLINT: the roles are built on the protocol core
namespace {

constexpr double kWindowSeconds = 5.0;
constexpr double kWalkerTimeoutSeconds = 1.5;

std::string Fixed(double value, int digits) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.*f", digits, value);
  return buffer;
}

}  // namespace

std::string Sparkline(std::span<const double> values, std::size_t width) {
  static const char* const kBlocks[] = {"\u2581", "\u2582", "\u2583", "\u2584",
                                        "\u2585", "\u2586", "\u2587", "\u2588"};
  if (values.empty() || width == 0) return "";
  const std::size_t buckets = std::min(width, values.size());
  std::vector<double> means(buckets, 0.0);
  for (std::size_t b = 0; b < buckets; ++b) {
    const std::size_t from = b * values.size() / buckets;
    const std::size_t to = (b + 1) * values.size() / buckets;
    for (std::size_t i = from; i < to; ++i) means[b] += values[i];
    means[b] /= static_cast<double>(to - from);
  }
  const auto [low, high] = std::minmax_element(means.begin(), means.end());
  std::string out;
  for (double m : means) {
    const double level = *high > *low ? (m - *low) / (*high - *low) : 0.5;
    out += kBlocks[std::min<std::size_t>(7, static_cast<std::size_t>(level * 8.0))];
  }
  return out;
}

void MonitorView::on_game_spec(const wire::GameSpec& spec) {
  if (spec_ && spec_->run_id() == spec.run_id()) return;
  spec_ = spec;
  try {
    config_ = ConfigOfGameSpec(spec);
  } catch (const UsageError&) {
    config_.reset();  // another build's parameters: the run is still shown
  }
  stats_.reset();
  last_episode_ = -1;
  rewards_.clear();
  steps_.clear();
  total_steps_ = 0;
}

void MonitorView::on_episode(const wire::EpisodeReport& report, double now_s) {
  if (spec_ && report.run_id() != spec_->run_id()) return;
  if (static_cast<std::int64_t>(report.episode()) <= last_episode_) return;
  last_episode_ = report.episode();
  rewards_.push_back(report.rewards().empty() ? 0.0 : report.rewards()[0]);
  total_steps_ += report.steps();
  steps_.emplace_back(now_s, total_steps_);
  while (steps_.size() > 2 && now_s - steps_.front().first > kWindowSeconds) steps_.pop_front();
}

void MonitorView::on_stats(const wire::StoreStats& stats) {
  if (spec_ && stats.run_id() != spec_->run_id()) return;
  stats_ = stats;
}

void MonitorView::on_heartbeat(const std::string& walker, double now_s) { walkers_[walker] = now_s; }

void MonitorView::on_walker_lost(const std::string& walker) { walkers_.erase(walker); }

int MonitorView::walkers_online(double now_s) const {
  int n = 0;
  for (const auto& [walker, seen] : walkers_) n += now_s - seen <= kWalkerTimeoutSeconds ? 1 : 0;
  return n;
}

std::optional<double> MonitorView::steps_per_second() const {
  if (steps_.size() < 2) return std::nullopt;
  const double dt = steps_.back().first - steps_.front().first;
  if (dt <= 0.05) return std::nullopt;  // history that arrived at once says nothing of speed
  return (steps_.back().second - steps_.front().second) / dt;
}

std::string MonitorView::render(double now_s) const {
  std::ostringstream out;
  if (spec_) {
    out << "run " << spec_->run_id() << "  game " << spec_->game_name() << "  "
        << (config_ ? config_->algorithm : std::string("?")) << "  " << (spec_->mode() == wire::RUN_MODE_LOCKSTEP ? "lockstep" : "async")
        << "\n";
  } else {
    out << "run (waiting for a GameSpec)\n";
  }
  out << "episode      " << last_episode_ + 1;
  if (config_) out << " / " << config_->episodes;
  const std::optional<double> rate = steps_per_second();
  out << "\nsteps/s      " << (rate ? Fixed(*rate, 0) : std::string("-")) << "\n";
  out << "reward (a1)  " << Sparkline(rewards_, 60);
  if (!rewards_.empty()) out << "  last " << Fixed(rewards_.back(), 1);
  out << "\n";
  if (stats_) {
    out << "store        " << Fixed(stats_->updates_per_second(), 0) << " updates/s, " << stats_->applied()
        << " applied, " << RejectedTotal(*stats_) << " rejected\n";
    // Each kind of bad input the store refused (design section 4), when any.
    std::string kinds;
    for (const auto& [kind, count] : RejectedByKind(*stats_)) {
      if (count > 0) kinds += (kinds.empty() ? "" : ", ") + std::string(kind) + " " + std::to_string(count);
    }
    if (!kinds.empty()) out << "  rejected   " << kinds << "\n";
  } else {
    out << "store        -\n";
  }
  out << "walkers      " << walkers_online(now_s) << " online\n";
  return out.str();
}

}  // namespace lamas::net
