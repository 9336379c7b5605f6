// `lamas simulate`: many seeded fault schedules of the whole networked topology
// in one process (common/sim/simulation.hpp). Schedule i has the seed
// S = --seed + i, which is both the run's seed and the fault schedule's, so
// `--seed S --schedules 1` replays it alone (with --trace, event by event).
#include <chrono>
#include <cstdio>
#include <ctime>
#include <cstdlib>
#include <iostream>
#include <memory>

#include "common/core/error.hpp"
#include "common/experiments/json_writer.hpp"
#include "common/protocol/run_spec.hpp"
#include "common/sim/simulation.hpp"
#include "services/lamas/cli_words.hpp"
#include "services/lamas/commands.hpp"
#include "services/lamas/run_flags.hpp"

namespace lamas {
namespace {

struct SimulateOptions {
  RunFlags run;
  std::string mode = "lockstep";
  int walkers = 3;
  int stores = 1;
  int max_staleness = 0;
  int schedules = 100;
  std::string faults = "all";
  bool json = false;
  bool trace = false;
  int hosts = 0;
  double wan_min_ms = 0;
  double wan_max_ms = 0;
  bool model_costs = false;
  double store_update_ns = -1;  // < 0: the CostModel's
  std::string placement = "spread";
  std::string table_check = "every";
};

// Simulated processing seconds of one role kind, summed over schedules.
struct KindSeconds {
  double max = 0.0;    // of the busiest node, per schedule
  double total = 0.0;  // of every node of the kind
  int nodes = 0;       // of the last schedule
  void add(const sim::ScheduleResult::KindBusy& b) {
    max += sim::Seconds(b.max);
    total += sim::Seconds(b.total);
    nodes = b.nodes;
  }
};

struct Totals {
  int schedules = 0;
  int passed = 0;
  std::vector<std::uint64_t> failing_seeds;
  sim::FaultCounts faults;
  double simulated_seconds = 0.0;
  std::uint64_t events = 0;
  std::uint64_t steps = 0;
  std::string table_sha256;  // of the last schedule
  double run_seconds = 0.0;  // simulated, from the start to the referee's end
  double store_busy_seconds = 0.0;
  std::uint64_t walker_updates = 0;
  std::uint64_t walker_updates_off_home = 0;
  KindSeconds referee, stores, agents, walkers;
};

// {"referee":{"max":0.91,"mean":0.91},...}: each kind's busiest node and its
// mean node busy fraction of the simulated run time (CostModel).
std::string BusyJson(const Totals& t) {
  const auto kind = [&](const KindSeconds& k) {
    JsonWriter j;
    j.begin_object()
        .field("max", t.run_seconds > 0 ? k.max / t.run_seconds : 0.0, 6)
        .field("mean", t.run_seconds > 0 && k.nodes > 0 ? k.total / k.nodes / t.run_seconds : 0.0, 6)
        .field("nodes", static_cast<std::int64_t>(k.nodes));
    return j.end_object().str();
  };
  JsonWriter json;
  json.begin_object()
      .raw_field("referee", kind(t.referee))
      .raw_field("store", kind(t.stores))
      .raw_field("agent", kind(t.agents))
      .raw_field("walker", kind(t.walkers));
  return json.end_object().str();
}

double CpuSeconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

std::string Json(const Totals& t, double wall_seconds, double cpu_seconds, const SimulateOptions& o,
                 const TrainRequest& request) {
  std::string seeds = "[";
  for (std::size_t i = 0; i < t.failing_seeds.size(); ++i) seeds += (i ? "," : "") + std::to_string(t.failing_seeds[i]);
  const auto per = [](double n, double d) { return d > 0 ? n / d : 0.0; };
  JsonWriter json;
  json.begin_object()
      .field("game", o.run.game)
      .field("mode", o.mode)
      .field("faults_enabled", o.faults)
      .field("walkers", o.walkers)
      .field("stores", o.stores)
      .field("max_staleness", o.max_staleness)
      .field("hosts", o.hosts)
      .field("wan_min_ms", o.wan_min_ms, 3)
      .field("wan_max_ms", o.wan_max_ms, 3)
      .field("placement", o.placement)
      .field("model_costs", o.model_costs)
      .field("episodes", request.config.episodes)
      .raw_field("seed", std::to_string(request.seed))
      .field("schedules", static_cast<std::int64_t>(t.schedules))
      .field("passed", static_cast<std::int64_t>(t.passed))
      .field("failed", static_cast<std::int64_t>(t.schedules - t.passed))
      .raw_field("failing_seeds", seeds + "]")
      .raw_field("faults", t.faults.json())
      .field("simulated_seconds", t.simulated_seconds, 6)
      .field("wall_seconds", wall_seconds, 6)
      .field("cpu_seconds", cpu_seconds, 6)
      .field("schedules_per_second", per(static_cast<double>(t.schedules), wall_seconds), 6)
      .field("schedules_per_cpu_second", per(static_cast<double>(t.schedules), cpu_seconds), 6)
      .field("steps", static_cast<std::int64_t>(t.steps))
      .field("events", static_cast<std::int64_t>(t.events))
      .field("simulated_run_seconds", t.run_seconds, 6)
      .field("simulated_steps_per_second", per(static_cast<double>(t.steps), t.run_seconds), 6)
      .field("store_load", per(t.store_busy_seconds, t.run_seconds), 6)
      .field("walker_updates", static_cast<std::int64_t>(t.walker_updates))
      .field("cross_partition_fraction",
             per(static_cast<double>(t.walker_updates_off_home),
                 static_cast<double>(t.walker_updates)),
             6)
      .raw_field("busy_fraction", BusyJson(t));
  if (t.schedules == 1) json.field("table_sha256", t.table_sha256);
  return json.end_object().str();
}

void RunSimulate(const SimulateOptions& o) {
  if (o.walkers < 0) throw UsageError("--walkers must be >= 0");
  if (o.schedules < 1) throw UsageError("--schedules must be >= 1");
  RunFlags run = o.run;
  run.given.try_emplace("episodes", "50");  // a schedule is short unless asked
  const TrainRequest request = ToTrainRequest(run);
  sim::SimConfig config;
  config.game = request.game;
  config.config = request.config;
  config.mode = protocol::ParseMode(o.mode, "--mode");
  config.walkers = o.walkers;
  config.stores = o.stores;
  config.max_staleness = o.max_staleness;
  config.faults = sim::ParseFaults(o.faults);
  config.keep_trace = o.trace;
  config.hosts = o.hosts;
  config.wan_min = std::chrono::duration_cast<sim::Time>(std::chrono::duration<double, std::milli>(o.wan_min_ms));
  config.wan_max = std::chrono::duration_cast<sim::Time>(std::chrono::duration<double, std::milli>(o.wan_max_ms));
  config.costs.enabled = o.model_costs;
  if (o.store_update_ns >= 0) {
    if (!o.model_costs) throw UsageError("--store-update-ns needs --model-costs");
    config.costs.store_per_update = sim::Time(static_cast<std::int64_t>(o.store_update_ns));
  }
  if (o.placement == "spread") {
    config.placement = sim::Placement::kSpread;
  } else if (o.placement == "game-host") {
    config.placement = sim::Placement::kGameHost;
  } else if (o.placement == "datacenter") {
    config.placement = sim::Placement::kDatacenter;
  } else {
    throw UsageError("--placement must be spread, game-host or datacenter, got " + o.placement);
  }
  const bool datacenter = config.placement == sim::Placement::kDatacenter;
  const int hosts_needed = 2 + (datacenter ? o.stores : 0);  // the game's host (and the stores'), one for the rest
  if (config.placement != sim::Placement::kSpread && o.hosts < hosts_needed) {
    throw UsageError("--placement " + o.placement + " needs --hosts " + std::to_string(hosts_needed) +
                     " or more (the game's host" + (datacenter ? ", one per store" : "") +
                     " and at least one for the rest), got " + std::to_string(o.hosts));
  }
  if (o.table_check != "every" && o.table_check != "end") {
    throw UsageError("--table-check must be every or end, got " + o.table_check);
  }
  config.check_table_every_change = o.table_check == "every";
  if (o.hosts < 0 || o.wan_min_ms < 0 || o.wan_max_ms < o.wan_min_ms) {
    throw UsageError("--hosts must be >= 0 and 0 <= --wan-min-ms <= --wan-max-ms");
  }
  // Refuses what the networked system does not run, before any schedule.
  (void)protocol::MakeRunSpec(config.game, config.config, request.seed, config.mode, 1, config.stores);

  const auto start = std::chrono::steady_clock::now();
  const double cpu_start = CpuSeconds();
  Totals totals;
  for (int i = 0; i < o.schedules; ++i) {
    const std::uint64_t seed = request.seed + static_cast<std::uint64_t>(i);
    config.seed = seed;
    const sim::Reference reference = sim::RunReference(config);
    const sim::ScheduleResult r = sim::RunSchedule(config, reference, seed);
    ++totals.schedules;
    totals.passed += r.passed ? 1 : 0;
    if (!r.passed) totals.failing_seeds.push_back(seed);
    totals.faults += r.faults;
    totals.simulated_seconds += sim::Seconds(r.simulated);
    totals.events += r.events;
    totals.steps += r.steps;
    totals.table_sha256 = r.table_sha256;
    totals.run_seconds += sim::Seconds(r.finished_at);
    totals.store_busy_seconds += sim::Seconds(r.store_busy);
    totals.walker_updates += r.walker_updates;
    totals.walker_updates_off_home += r.walker_updates_off_home;
    totals.referee.add(r.referee_busy);
    totals.stores.add(r.stores_busy);
    totals.agents.add(r.agents_busy);
    totals.walkers.add(r.walkers_busy);
    if (!r.passed || o.trace) std::cerr << r.report();
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double cpu = CpuSeconds() - cpu_start;
  if (o.json) {
    std::cout << Json(totals, wall, cpu, o, request) << std::endl;
  } else {
    char figures[160];
    std::snprintf(figures, sizeof figures, "%.1f s wall, %.0f schedules/s, %.0f simulated s", wall,
                  wall > 0 ? totals.schedules / wall : 0.0, totals.simulated_seconds);
    std::cout << totals.passed << " of " << totals.schedules << " schedules passed (" << o.run.game << ", "
              << o.mode << ", faults " << o.faults << ", " << o.walkers << " walkers, "
              << (o.stores > 1 ? std::to_string(o.stores) + " store partitions, " : "") << request.config.episodes
              << " episodes; seeds " << request.seed << ".." << request.seed + static_cast<std::uint64_t>(o.schedules) - 1
              << ") in " << figures << "\n"
              << (totals.passed == totals.schedules ? "faults survived: " : "faults: ") << totals.faults.text()
              << "\n";
    if (totals.schedules == 1) std::cout << "table_sha256: " << totals.table_sha256 << "\n";
    for (std::uint64_t seed : totals.failing_seeds) {
      std::cout << "failed: seed " << seed << "; replay: lamas simulate --game " << o.run.game << " --mode " << o.mode
                << " --walkers " << o.walkers
                << (o.stores > 1 ? " --stores " + std::to_string(o.stores) : "") << " --episodes " << request.config.episodes << " --faults " << o.faults
                << " --seed " << seed << " --schedules 1 --trace\n";
    }
  }
  std::cout.flush();
  if (totals.passed != totals.schedules) std::exit(1);
}

}  // namespace

void AddSimulateCommand(CLI::App& app) {
  auto o = std::make_shared<SimulateOptions>();
  CLI::App* simulate = app.add_subcommand(
      "simulate", "run the networked topology in one process under seeded fault schedules (deterministic)");
  AddRunFlags(*simulate, o->run, /*with_runs=*/false);
  simulate->add_option("--mode", o->mode, "lockstep | async")->capture_default_str();
  simulate->add_option("--walkers", o->walkers, "dummy walkers at the start (more may join)")->capture_default_str();
  simulate->add_option("--stores", o->stores, "store partitions the table is split over (issue 14)")
      ->capture_default_str();
  simulate
      ->add_option("--max-staleness", o->max_staleness,
                   "async: steps the store's table may lag behind the agents, whose own updates "
                   "are always in theirs")
      ->capture_default_str()
      ->check(AtLeast(0));
  simulate->add_option("--schedules", o->schedules, "fault schedules; schedule i has seed --seed + i")
      ->capture_default_str();
  simulate->add_option("--faults", o->faults, "none | network | crash | all")->capture_default_str();
  simulate->add_flag("--json", o->json, "print one JSON object on stdout");
  simulate->add_option("--hosts", o->hosts, "simulated hosts the processes are spread over (0: one each)")
      ->capture_default_str();
  simulate->add_option("--wan-min-ms", o->wan_min_ms, "one-way latency between two hosts: at least")
      ->capture_default_str();
  simulate->add_option("--wan-max-ms", o->wan_max_ms, "... at most (0: the LAN default)")->capture_default_str();
  simulate->add_flag("--model-costs", o->model_costs,
                     "the roles' processing takes simulated time (measured costs, docs/simulator.md)");
  simulate->add_option("--store-update-ns", o->store_update_ns,
                       "with --model-costs: the store's cost of one applied update, ns (default: the CostModel's)");
  simulate->add_option("--placement", o->placement,
                       "with --hosts: spread (round-robin) | game-host (referee and agents share host 0) | "
                       "datacenter (game-host, and each store on its own host in host 0's site, no WAN between them)")
      ->capture_default_str();
  simulate->add_option("--table-check", o->table_check,
                       "every: check the stores' tables after every change; end: only the end state (large tables)")
      ->capture_default_str();
  simulate->add_flag("--trace", o->trace, "print every schedule's whole event trace on stderr");
  simulate->callback([o] { RunSimulate(*o); });
}

}  // namespace lamas
