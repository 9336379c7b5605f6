#include "common/net/automata_store.hpp"

#include <iostream>
#include <map>

#include "common/dds/waitset_loop.hpp"
#include "common/net/assignment.hpp"
#include "common/net/net_node.hpp"
#include "common/net/store_core.hpp"
#include "common/net/table_replica.hpp"

namespace lamas::net {
namespace {

using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;

double Seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

class StoreSession {
 public:
  StoreSession(const StoreOptions& options, NetNode& node, RunSpec spec)
      : options_(options),
        spec_(std::move(spec)),
        shards_(node.shard),
        stats_(node.store_stats),
        assignments_(node.assignment),
        batches_(node.reinforcement),
        ticks_(node.tick),
        heartbeats_(node.heartbeat),
        reports_(node.episode_report),
        table_(*spec_.game),
        layout_(spec_),
        collector_(spec_, layout_, table_),
        changed_(NumShards(spec_), 0),
        roster_(milliseconds(options.walker_timeout_ms)) {}

  RunEnd run(StopSource& stop) {
    dds::WaitSetLoop loop;
    StopScope scope(stop, loop);
    for (const dds::ReaderBase* r : std::initializer_list<const dds::ReaderBase*>{
             &batches_, &ticks_, &heartbeats_, &reports_}) {
      loop.attach(*r);
    }
    publish_all(0);
    reassign();
    started_ = Clock::now();
    for (;;) {
      if (loop.wait(milliseconds(10)).stopped) return RunEnd::kStopped;
      const Clock::time_point now = Clock::now();
      take_heartbeats(now);
      if (roster_.expire(now)) reassign();
      if (spec_.mode == RunMode::kLockstep) {
        for (const wire::Tick& tick : ticks_.take()) collector_.on_tick(tick);
      } else {
        ticks_.take();
      }
      take_batches();
      if (spec_.mode == RunMode::kLockstep && collector_.try_apply(table_, counters_)) {
        publish_all(collector_.step());
      }
      if (spec_.mode == RunMode::kAsync && now >= next_publish_) publish_changed(now);
      if (now - last_stats_ >= milliseconds(options_.stats_ms)) publish_stats(now);
      if (final_report_seen()) break;
    }
    if (spec_.mode == RunMode::kAsync) drain(loop);
    publish_stats(Clock::now());
    Flush(shards_, milliseconds(3000));
    Flush(stats_, milliseconds(1000));
    summary();
    return RunEnd::kFinished;
  }

 private:
  void publish_all(std::uint64_t version) {
    version_ = version;
    for (std::uint32_t s = 0; s < changed_.size(); ++s) {
      shards_.write(MakeShard(spec_, table_, s, version));
      changed_[s] = 0;
    }
  }

  // Publishing takes at most about a fifth of the store's time, so a large
  // table does not starve ingest.
  void publish_changed(Clock::time_point now) {
    version_ = counters_.applied;
    for (std::uint32_t s = 0; s < changed_.size(); ++s) {
      if (!changed_[s]) continue;
      shards_.write(MakeShard(spec_, table_, s, version_));
      changed_[s] = 0;
    }
    const Clock::time_point done = Clock::now();
    next_publish_ = done + milliseconds(options_.publish_ms) + 4 * (done - now);
  }

  void publish_stats(Clock::time_point now) {
    const double dt = Seconds(now - last_stats_);
    const double rate = dt > 0 ? static_cast<double>(counters_.applied - applied_at_stats_) / dt : 0;
    if (rate > peak_rate_) peak_rate_ = rate;
    stats_.write(ToStoreStats(spec_, counters_, version_, rate));
    last_stats_ = now;
    applied_at_stats_ = counters_.applied;
  }

  void take_heartbeats(Clock::time_point now) {
    bool changed = false;
    for (const auto& sample : heartbeats_.take_samples()) {
      if (sample.valid) {
        if (sample.data.run_id() != spec_.run_id) continue;
        walker_of_[sample.instance] = sample.data.walker().to_string();
        changed |= roster_.seen(sample.data.walker().to_string(), now);
      } else if (!sample.alive) {
        const auto it = walker_of_.find(sample.instance);
        if (it != walker_of_.end()) changed |= roster_.lost(it->second);
      }
    }
    if (changed) reassign();
  }

  void reassign() {
    ++epoch_;
    const std::map<std::string, std::vector<int>> next = AssignGroups(spec_.dummy_groups, roster_.live());
    for (const auto& [walker, groups] : assigned_) {
      if (next.count(walker) == 0) write_assignment(walker, {});
    }
    for (const auto& [walker, groups] : next) write_assignment(walker, groups);
    assigned_ = next;
    if (options_.verbose) {
      std::cerr << "lamas-store: epoch " << epoch_ << ": " << next.size() << " walker(s)\n";
    }
  }

  void write_assignment(const std::string& walker, const std::vector<int>& groups) {
    wire::WalkerAssignment out;
    out.walker(walker);
    out.run_id(spec_.run_id);
    out.epoch(epoch_);
    for (int g : groups) out.dummy_states().push_back(layout_.position(g));
    assignments_.write(out);
  }

  void take_batches() {
    for (const wire::ReinforcementBatch& batch : batches_.take()) {
      if (spec_.mode == RunMode::kLockstep) {
        collector_.on_batch(batch, counters_);
      } else {
        ApplyBatch(spec_, batch, table_, counters_, changed_);
      }
      last_batch_ = Clock::now();
    }
  }

  bool final_report_seen() {
    for (const wire::EpisodeReport& report : reports_.take()) {
      if (IsFinalReport(spec_, report)) final_seen_ = true;
    }
    return final_seen_;
  }

  // Async end: apply what is still in flight (the agents' last updates, the
  // walkers' last batches), then publish the final table.
  void drain(dds::WaitSetLoop& loop) {
    const Clock::time_point deadline = Clock::now() + milliseconds(10000);
    last_batch_ = Clock::now();
    while (Clock::now() - last_batch_ < milliseconds(300) && Clock::now() < deadline) {
      if (loop.wait(milliseconds(20)).stopped) break;
      take_batches();
      ticks_.take();
      heartbeats_.take();
      reports_.take();
    }
    publish_all(kFinalVersion);
  }

  void summary() const {
    const double seconds = Seconds(Clock::now() - started_);
    std::cerr << "lamas-store: run " << spec_.run_id << ": applied " << counters_.applied
              << " updates in " << counters_.batches << " batches (" << seconds << " s, peak "
              << static_cast<std::int64_t>(peak_rate_) << "/s), rejected " << counters_.rejected()
              << ", duplicates " << counters_.duplicates << ", conflicts " << counters_.conflicts
              << "\n";
  }

  const StoreOptions& options_;
  RunSpec spec_;
  dds::Writer<wire::AutomatonShard> shards_;
  dds::Writer<wire::StoreStats> stats_;
  dds::Writer<wire::WalkerAssignment> assignments_;
  dds::Reader<wire::ReinforcementBatch> batches_;
  dds::Reader<wire::Tick> ticks_;
  dds::Reader<wire::WalkerHeartbeat> heartbeats_;
  dds::Reader<wire::EpisodeReport> reports_;
  ProbabilityTable table_;
  DummyLayout layout_;
  LockstepCollector collector_;
  StoreCounters counters_;
  std::vector<std::uint8_t> changed_;
  WalkerRoster roster_;
  std::map<eprosima::fastdds::dds::InstanceHandle_t, std::string> walker_of_;
  std::map<std::string, std::vector<int>> assigned_;
  std::uint64_t epoch_ = 0;
  std::uint64_t version_ = 0;
  bool final_seen_ = false;
  Clock::time_point started_ = Clock::now();
  Clock::time_point last_stats_ = Clock::now();
  Clock::time_point next_publish_ = Clock::now();
  Clock::time_point last_batch_ = Clock::now();
  std::uint64_t applied_at_stats_ = 0;
  double peak_rate_ = 0.0;
};

}  // namespace

void AddStoreFlags(CLI::App& app, StoreOptions& options) {
  AddNodeFlags(app, options.node);
  app.add_option("--run-id", options.run_id, "serve this run only (0: the first run seen)");
  app.add_option("--expect-game-hash", options.expect_game_hash,
                 "refuse a run whose game has another SHA-256");
  app.add_option("--publish-ms", options.publish_ms, "async: shard publication period")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app.add_option("--stats-ms", options.stats_ms, "StoreStats period")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app.add_option("--walker-timeout-ms", options.walker_timeout_ms,
                 "drop a walker silent this long (liveliness loss drops it sooner)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app.add_flag("--verbose", options.verbose, "log walker reassignments");
}

AutomataStore::AutomataStore(StoreOptions options, StopSource& stop)
    : options_(std::move(options)), stop_(stop) {}

RunEnd AutomataStore::run() {
  NetNode node(options_.node);
  std::optional<RunSpec> spec = AwaitRunSpec(node, stop_, options_.expect_game_hash, options_.run_id);
  if (!spec) return RunEnd::kStopped;
  StoreSession session(options_, node, std::move(*spec));
  return session.run(stop_);
}

}  // namespace lamas::net
