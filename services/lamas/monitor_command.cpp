// `lamas monitor`: a live text view of a networked run (common/net/monitor_view.hpp).
// It ends by itself when the run it shows has finished (exit 0), unless
// --follow keeps it watching for the next run; --once prints one view and
// exits 3 (a RuntimeFailure) when no run could be read.
#include <iostream>
#include <map>
#include <memory>

#include "common/core/error.hpp"
#include "common/dds/participant_census.hpp"
#include "common/dds/signal_stop.hpp"
#include "common/dds/waitset_loop.hpp"
#include "common/experiments/progress.hpp"
#include "common/experiments/resource_usage.hpp"
#include "common/net/monitor_view.hpp"
#include "common/net/net_node.hpp"
#include "services/lamas/launch_command.hpp"

namespace lamas {
namespace {

struct MonitorOptions {
  net::NodeOptions node;
  bool once = false;
  bool follow = false;
  double seconds = 0;  // 0: until the run ends (or Ctrl-C)
};

// Why --once found no run, as one line.
std::string NoRun(const MonitorOptions& o, const net::MonitorView& view) {
  if (view.unreadable_run()) {
    return "participants on domain " + std::to_string(o.node.domain) +
           " but no GameSpec could be read: the run is probably secure; give --security DIR";
  }
  return "no run found on domain " + std::to_string(o.node.domain);
}

void RunMonitor(const MonitorOptions& o) {
  dds::SignalStop signals([] {});
  net::NetNode node(o.node);
  const dds::ParticipantCensus census(node.participant);
  dds::Reader<wire::GameSpec> specs(node.game_spec);
  dds::Reader<wire::EpisodeReport> reports(node.episode_report);
  dds::Reader<wire::StoreStats> stats(node.store_stats);
  dds::Reader<wire::WalkerHeartbeat> beats(node.heartbeat);
  dds::Reader<wire::AutomatonShard> shards(node.shard);
  dds::WaitSetLoop loop;
  for (const dds::ReaderBase* r :
       std::initializer_list<const dds::ReaderBase*>{&specs, &reports, &stats, &beats, &shards}) {
    loop.attach(*r);
  }
  net::MonitorView view;
  std::map<eprosima::fastdds::dds::InstanceHandle_t, std::string> walker_of;
  const Stopwatch clock;
  const bool terminal = ProgressBar::StderrIsTerminal() && !o.once;
  const auto draw = [&](double now) {
    std::cout << (terminal ? "\x1b[H\x1b[2J" : "\n") << view.render(now) << std::flush;
  };
  // --once waits for the first data (at most --seconds, default 5 s), then a little more for the rest.
  const double limit = o.seconds > 0 ? o.seconds : (o.once ? 5.0 : 0.0);
  double first_data = -1, next_draw = 0;
  while (signals.received() == 0) {
    loop.wait(std::chrono::milliseconds(100));
    const double now = clock.seconds();
    for (const auto& s : specs.take()) view.on_game_spec(s);
    for (const auto& r : reports.take()) view.on_episode(r, now);
    for (const auto& s : stats.take()) view.on_stats(s);
    for (const auto& s : shards.take()) view.on_shard(s);
    for (const auto& b : beats.take_samples()) {
      if (b.valid) {
        walker_of[b.instance] = b.data.walker().to_string();
        view.on_heartbeat(walker_of[b.instance], now);
      } else if (!b.alive && walker_of.count(b.instance)) {
        view.on_walker_lost(walker_of[b.instance]);
      }
    }
    view.on_participants(census.count());
    if (first_data < 0 && view.has_data()) first_data = now;
    if (o.once) {
      if ((first_data >= 0 && now - first_data > 1.5) || (limit > 0 && now >= limit)) break;
      continue;
    }
    if (view.finished() && !o.follow) {
      draw(now);  // the final figures
      return;
    }
    if (now >= next_draw) {
      draw(now);
      next_draw = now + 0.5;
    }
    if (limit > 0 && now >= limit) break;
  }
  if (!o.once) return;
  std::cout << view.render(clock.seconds()) << std::flush;
  if (!view.has_data()) throw RuntimeFailure(NoRun(o, view));
}

}  // namespace

void AddMonitorCommand(CLI::App& app) {
  auto o = std::make_shared<MonitorOptions>();
  CLI::App* monitor = app.add_subcommand("monitor", "a live view of a networked run on a DDS domain");
  net::AddNodeFlags(*monitor, o->node);
  monitor->add_flag("--once", o->once,
                    "print one view once the run's data has arrived, then exit (3 when no run was found)");
  monitor->add_flag("--follow", o->follow, "keep watching after the run has finished, for the next one");
  monitor->add_option("--seconds", o->seconds, "exit after this many seconds (0: when the run has finished)")
      ->capture_default_str();
  monitor->callback([o] { RunMonitor(*o); });
}

}  // namespace lamas
