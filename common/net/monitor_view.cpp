#include "common/net/monitor_view.hpp"

#include <algorithm>
#include <cstdio>
#include <sstream>

#include "common/core/error.hpp"
#include "common/core/number_text.hpp"
#include "common/protocol/store_core.hpp"

namespace lamas::protocol {}
namespace lamas::net {
using namespace lamas::protocol;  // NOLINT: the roles are built on the protocol core
namespace {

constexpr double kWindowSeconds = 5.0;
constexpr double kWalkerTimeoutSeconds = 1.5;
constexpr std::size_t kSparklineWidth = 60;
constexpr double kSameArrivalSeconds = 0.02;

std::string Fixed(double value, int digits) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.*f", digits, value);
  return buffer;
}

std::vector<double> BucketMeans(std::span<const double> values, std::size_t width) {
  if (values.empty() || width == 0) return {};
  const std::size_t buckets = std::min(width, values.size());
  std::vector<double> means(buckets, 0.0);
  for (std::size_t b = 0; b < buckets; ++b) {
    const std::size_t from = b * values.size() / buckets;
    const std::size_t to = (b + 1) * values.size() / buckets;
    for (std::size_t i = from; i < to; ++i) means[b] += values[i];
    means[b] /= static_cast<double>(to - from);
  }
  return means;
}

// "1 h 02 min", "3 min 05 s", "42 s".
std::string Duration(double seconds) {
  const long s = static_cast<long>(seconds + 0.5);
  char buffer[64];
  if (s >= 3600) {
    std::snprintf(buffer, sizeof(buffer), "%ld h %02ld min", s / 3600, s / 60 % 60);
  } else if (s >= 60) {
    std::snprintf(buffer, sizeof(buffer), "%ld min %02ld s", s / 60, s % 60);
  } else {
    std::snprintf(buffer, sizeof(buffer), "%ld s", s);
  }
  return buffer;
}

}  // namespace

std::string Sparkline(std::span<const double> values, std::size_t width) {
  static const char* const kBlocks[] = {"\u2581", "\u2582", "\u2583", "\u2584",
                                        "\u2585", "\u2586", "\u2587", "\u2588"};
  const std::vector<double> means = BucketMeans(values, width);
  if (means.empty()) return "";
  const auto [low, high] = std::minmax_element(means.begin(), means.end());
  std::string out;
  for (double m : means) {
    const double level = *high > *low ? (m - *low) / (*high - *low) : 0.5;
    out += kBlocks[std::min<std::size_t>(7, static_cast<std::size_t>(level * 8.0))];
  }
  return out;
}

std::pair<double, double> SparklineScale(std::span<const double> values, std::size_t width) {
  const std::vector<double> means = BucketMeans(values, width);
  if (means.empty()) return {0.0, 0.0};
  const auto [low, high] = std::minmax_element(means.begin(), means.end());
  return {*low, *high};
}

void MonitorView::on_game_spec(const wire::GameSpec& spec) {
  if (spec_ && spec_->run_id() == spec.run_id()) return;
  spec_ = spec;
  try {
    config_ = ConfigOfGameSpec(spec);
  } catch (const UsageError&) {
    config_.reset();  // another build's parameters: the run is still shown
  }
  try {
    nash_ = std::make_unique<NashWatch>(spec);
  } catch (const UsageError&) {
    nash_.reset();  // a game this build cannot decode: no Nash-path status
  }
  stats_.clear();
  last_episode_ = -1;
  rewards_.assign(spec.num_agents(), {});
  progress_.clear();
  total_steps_ = 0;
  first_episode_s_ = last_episode_s_ = -1;
}

void MonitorView::on_episode(const wire::EpisodeReport& report, double now_s) {
  if (spec_ && report.run_id() != spec_->run_id()) return;
  if (static_cast<std::int64_t>(report.episode()) <= last_episode_) return;
  last_episode_ = report.episode();
  if (rewards_.size() < report.rewards().size()) rewards_.resize(report.rewards().size());
  for (std::size_t i = 0; i < rewards_.size(); ++i) {
    rewards_[i].push_back(i < report.rewards().size() ? report.rewards()[i] : 0.0);
  }
  total_steps_ += report.steps();
  if (first_episode_s_ < 0) first_episode_s_ = now_s;
  last_episode_s_ = now_s;
  // Reports that arrive together (the durable history a late monitor gets
  // at once) are one point: they say where the run is, not how fast it goes.
  const Progress point{now_s, total_steps_, static_cast<double>(last_episode_ + 1)};
  if (!progress_.empty() && now_s - progress_.back().at_s < kSameArrivalSeconds) {
    progress_.back() = point;
  } else {
    progress_.push_back(point);
  }
  while (progress_.size() > 2 && now_s - progress_.front().at_s > kWindowSeconds) progress_.pop_front();
}

void MonitorView::on_stats(const wire::StoreStats& stats) {
  if (spec_ && stats.run_id() != spec_->run_id()) return;
  stats_[stats.partition()] = stats;
}

void MonitorView::on_shard(const wire::AutomatonShard& shard) {
  if (nash_) nash_->on_shard(shard);
}

void MonitorView::on_heartbeat(const std::string& walker, double now_s) { walkers_[walker] = now_s; }

void MonitorView::on_walker_lost(const std::string& walker) { walkers_.erase(walker); }

bool MonitorView::finished() const {
  return config_.has_value() && last_episode_ + 1 >= static_cast<std::int64_t>(config_->episodes);
}

std::optional<std::uint64_t> MonitorView::run_id() const {
  if (!spec_) return std::nullopt;
  return spec_->run_id();
}

int MonitorView::walkers_online(double now_s) const {
  int n = 0;
  for (const auto& [walker, seen] : walkers_) n += now_s - seen <= kWalkerTimeoutSeconds ? 1 : 0;
  return n;
}

std::optional<double> MonitorView::steps_per_second() const {
  if (progress_.size() < 2) return std::nullopt;
  const double dt = progress_.back().at_s - progress_.front().at_s;
  if (dt <= 0.05) return std::nullopt;  // history that arrived at once says nothing of speed
  return (progress_.back().steps - progress_.front().steps) / dt;
}

std::optional<double> MonitorView::seconds_left() const {
  if (!config_ || progress_.size() < 2) return std::nullopt;
  const double dt = progress_.back().at_s - progress_.front().at_s;
  const double episodes = progress_.back().episodes - progress_.front().episodes;
  if (dt <= 0.05 || episodes <= 0) return std::nullopt;
  return (static_cast<double>(config_->episodes) - progress_.back().episodes) * dt / episodes;
}

std::string MonitorView::nash_status() const {
  if (!nash_) return "-";
  const std::optional<NashWatch::Verdict> v = nash_->verdict();
  if (!v) return "- (waiting for the whole table)";
  return v->on_path ? "yes: the greedy policy follows a Nash path" : "not yet: the greedy policy misses a Nash path";
}

void MonitorView::render_rewards(std::ostream& out) const {
  const std::size_t agents = std::max<std::size_t>(1, rewards_.size());
  for (std::size_t i = 0; i < agents; ++i) {
    const std::string label = "reward a" + std::to_string(i + 1);
    out << label << std::string(label.size() < 13 ? 13 - label.size() : 1, ' ');
    if (i >= rewards_.size() || rewards_[i].empty()) {
      out << "-\n";
      continue;
    }
    const std::vector<double>& values = rewards_[i];
    const auto [low, high] = SparklineScale(values, kSparklineWidth);
    out << Sparkline(values, kSparklineWidth) << "  " << "\u2581 " << RoundedText(low, 3) << " .. \u2588 "
        << RoundedText(high, 3) << ", last " << Fixed(values.back(), 1) << "\n";
  }
}

std::string MonitorView::render(double now_s) const {
  std::ostringstream out;
  if (spec_) {
    out << "run " << spec_->run_id() << "  game " << spec_->game_name() << "  "
        << (config_ ? config_->algorithm : std::string("?")) << "  "
        << (spec_->mode() == wire::RUN_MODE_LOCKSTEP ? "lockstep" : "async") << (finished() ? "  finished" : "")
        << "\n";
  } else if (participants_ > 0) {
    out << "run (" << participants_ << (participants_ == 1 ? " participant" : " participants")
        << " seen, but no GameSpec can be read: the run is probably secure; give --security DIR)\n";
  } else {
    out << "run (waiting for a GameSpec)\n";
  }
  out << "episode      " << last_episode_ + 1;
  if (config_) out << " / " << config_->episodes;
  out << "\n";
  if (finished()) {
    out << "time         " << Duration(std::max(0.0, last_episode_s_ - first_episode_s_))
        << " seen by this monitor; finished\n";
  } else {
    const std::optional<double> left = seconds_left();
    out << "time left    " << (left ? Duration(*left) : std::string("-")) << "\n";
  }
  const std::optional<double> rate = steps_per_second();
  out << "steps/s      " << (rate ? Fixed(*rate, 0) : std::string("-")) << "\n";
  render_rewards(out);
  out << "Nash path    " << nash_status() << "\n";
  if (!stats_.empty()) {
    // The store partitions' figures, added up.
    double store_rate = 0;
    for (const auto& [partition, stats] : stats_) store_rate += stats.updates_per_second();
    const protocol::StoreCounters sum = protocol::CountersOfPartitions(stats_);
    out << (stats_.size() == 1 ? std::string("store        ")
                               : "stores (" + std::to_string(stats_.size()) + ")   ")
        << Fixed(store_rate, 0) << " updates/s, " << sum.applied << " applied, " << sum.rejected() << " rejected\n";
    // Each kind of bad input the stores refused (design section 4), when any.
    std::string kinds;
    for (const protocol::CounterField& f : protocol::CounterFields()) {
      const std::uint64_t count = sum.*f.member;
      if (f.rejection && count > 0) kinds += (kinds.empty() ? "" : ", ") + std::string(f.name) + " " + std::to_string(count);
    }
    if (!kinds.empty()) out << "  rejected   " << kinds << "\n";
  } else {
    out << "store        -\n";
  }
  out << "walkers      " << walkers_online(now_s) << " online\n";
  return out.str();
}

}  // namespace lamas::net
