#include "common/sim/simulation.hpp"

#include <algorithm>
#include <cstdio>
#include <optional>

#include "common/core/error.hpp"
#include "common/experiments/train_runner.hpp"
#include "common/sim/checks.hpp"
#include "common/sim/cluster.hpp"
#include "common/sim/sim_disk.hpp"
#include "common/sim/sim_roles.hpp"

namespace lamas::sim {
namespace {

using protocol::RoleKind;
using protocol::RunMode;

// What a role publishes in answer to a sample (never to another run's).
bool Answers(Topic topic) {
  return topic == Topic::kAction || topic == Topic::kReinforcement || topic == Topic::kTick ||
         topic == Topic::kTransition;
}

constexpr Time kSupervisorRestart = Ms(500);  // `lamas launch` restarts a failed role after about this
constexpr Time kDrain = Sec(60);              // after RunFinished, every role must finish within this

class Schedule : public ClusterHooks {
 public:
  Schedule(const SimConfig& config, const Reference& reference, std::uint64_t seed)
      : config_(config),
        reference_(reference),
        factory_(config.factory != nullptr ? *config.factory : default_factory_),
        seed_(seed),
        rng_(seed),
        spec_(protocol::MakeRunSpec(config.game, config.config, config.seed, config.mode, RunIdFor(seed), config.stores)),
        layout_(*config.game),
        plan_(MakePlan()),
        trace_(config.trace_tail, config.keep_trace),
        cluster_(rng_.next(), plan_.link, *this, trace_),
        assignments_(spec_, layout_),
        reports_(spec_.run_id) {}

  ScheduleResult run() {
    build();
    apply_plan();
    // A step is a handful of one-way hops: under WAN latency (Build 9) each
    // of them may take wan_max. A lockstep step over several store partitions
    // has one more, the partitions' ready_version announcements to each
    // other: K(K - 1) reliable samples, any of which a lossy link repairs
    // only after kRepairDelay to three times it, holding back its stream.
    const bool barrier = config_.mode == RunMode::kLockstep && spec_.partitions > 1;
    const Time per_step = Ms(20) + config_.wan_max * 10 + (barrier ? 3 * kRepairDelay : Time(0));
    const std::uint64_t work =
        config_.mode == RunMode::kLockstep
            ? reference_.steps
            : static_cast<std::uint64_t>(config_.config.episodes) * static_cast<std::uint64_t>(config_.config.max_steps);
    liveness_deadline_ = plan_.last_fault + Sec(60) + per_step * static_cast<std::int64_t>(work);
    cluster_.run(liveness_deadline_ + kDrain);
    return result();
  }

 private:
  static std::uint64_t RunIdFor(std::uint64_t seed) { return Mix64(seed ^ 0x6c616d6173ull) | 1; }

  FaultPlan MakePlan() {
    const Topology topology{
        .agents = config_.game->num_agents(), .walkers = config_.walkers, .stores = config_.stores, .mode = config_.mode};
    // Faults fall while the run is going: about a millisecond a step without
    // them, several with them (re-announced steps, restarts).
    const Time window = std::max(Sec(2), Ms(4) * static_cast<std::int64_t>(reference_.steps));
    SimRng plan_rng = rng_.split();
    if (config_.plan) return *config_.plan;
    return MakeFaultPlan(config_.faults, topology, window, plan_rng);
  }

  // ---- topology -----------------------------------------------------------

  // Placement::kSpread: round-robin over every host. kGameHost: the referee
  // and the agents share host 0, the rest go round-robin over hosts
  // 1..hosts-1. kDatacenter: as kGameHost, and store partition p has host
  // 1 + p in the same site as host 0 (no WAN between them).
  int host_for(RoleKind kind, int partition) {
    if (config_.hosts <= 0) return cluster_.add_host();
    while (cluster_.network().num_hosts() < config_.hosts) cluster_.add_host();
    if (config_.placement == Placement::kSpread || config_.hosts < 2) return placed_++ % config_.hosts;
    if (kind == RoleKind::kReferee || kind == RoleKind::kAgent) return 0;
    const int site = site_hosts();
    if (config_.placement == Placement::kDatacenter && kind == RoleKind::kStore) return 1 + partition % (site - 1);
    if (config_.hosts <= site) return placed_++ % config_.hosts;
    return site + placed_++ % (config_.hosts - site);
  }
  // Hosts 0..site_hosts()-1 share one site (LAN latency between them).
  int site_hosts() const {
    return config_.placement == Placement::kDatacenter ? 1 + config_.stores : 1;
  }

  NodeClock clock() {
    NodeClock c;
    c.offset = Sec(1000);  // a steady clock of a machine up for a while
    if (plan_.clock_offset_max_s > 0) c.offset += Time(static_cast<std::int64_t>(rng_.uniform() * plan_.clock_offset_max_s * 1e9));
    if (plan_.clock_drift_max_ppm > 0) c.drift_ppm = (2 * rng_.uniform() - 1) * plan_.clock_drift_max_ppm;
    return c;
  }

  // The processing time of a call of a `kind` role (CostModel).
  std::function<Time(const protocol::Delivery*, const protocol::Outbox&)> cost_of(RoleKind kind) const {
    if (!config_.costs.enabled || kind == RoleKind::kMonitor) return {};
    const CostModel m = config_.costs;
    return [m, kind](const protocol::Delivery* d, const protocol::Outbox& out) {
      Time t = m.per_call;
      if (d != nullptr) {
        if (const auto* shard = std::get_if<wire::AutomatonShard>(d->payload)) {
          if (kind != RoleKind::kStore) t += m.shard_decode_per_automaton * static_cast<std::int64_t>(shard->count());
        } else if (const auto* batch = std::get_if<wire::ReinforcementBatch>(d->payload)) {
          if (kind == RoleKind::kStore) t += m.store_per_update * static_cast<std::int64_t>(batch->reinforcements().size());
        }
      }
      for (const protocol::Effect& e : out.effects) {
        if (const auto* w = std::get_if<protocol::CheckpointWrite>(&e)) {
          const auto automata =
              w->step ? w->step->changed_first_size() : w->checkpoint.num_automata();
          t += m.checkpoint_per_automaton * static_cast<std::int64_t>(automata);
        }
        const auto* p = std::get_if<Payload>(&e);
        if (p == nullptr) continue;
        if (const auto* shard = std::get_if<wire::AutomatonShard>(p)) {
          t += m.shard_encode_per_automaton * static_cast<std::int64_t>(shard->count());
        } else if (std::holds_alternative<wire::AgentAction>(*p)) {
          t += m.agent_action;
        } else if (const auto* batch = std::get_if<wire::ReinforcementBatch>(p)) {
          t += (kind == RoleKind::kAgent ? m.agent_update : m.walker_per_update) *
               static_cast<std::int64_t>(batch->reinforcements().size());
        }
      }
      return t;
    };
  }

  int add(const std::string& name, RoleKind kind, RoleMaker make, TopicMask writes_too = 0, int partition = -1) {
    NodeSpec spec;
    spec.name = name;
    spec.host = host_for(kind, partition);
    spec.partition = partition;
    spec.reads = MaskOf(protocol::TopicsReadBy(kind, spec_.partitions));
    spec.writes = MaskOf(protocol::TopicsWrittenBy(kind)) | writes_too;
    spec.clock = clock();
    spec.make = std::move(make);
    spec.cost = cost_of(kind);
    return cluster_.add_node(std::move(spec));
  }

  void build() {
    const bool lockstep = config_.mode == RunMode::kLockstep;
    referee_ = add("referee", RoleKind::kReferee, [this, lockstep](std::uint32_t incarnation) {
      protocol::RefereeConfig c;
      c.spec = spec_;
      // Whoever is there after the start grace (design section 2: a run never
      // waits for a fixed walker count; lockstep stores compute the groups of
      // missing walkers themselves). 200 ms, not production's 2 s: the walkers
      // boot within 50 ms, and the plan's faults fall in the run, not before it.
      c.start_grace = Ms(200);
      c.track_nash = false;
      // A restarted lockstep referee continues from the store's checkpoint
      // (partition 0's over several partitions: it follows the run position).
      if (lockstep && incarnation > 1) {
        if (std::optional<protocol::Resumed> r = disks_[0].resumable()) c.resume = std::move(*r);
      }
      return factory_.referee(std::move(c));
    });
    const int K = spec_.partitions;
    disks_.resize(K);
    store_machines_.assign(K, nullptr);
    last_applied_.assign(K, kUnknown);
    for (int p = 0; p < K; ++p) {
      batches_.emplace_back(spec_, layout_);
      const std::string name = K == 1 ? "store" : "store-" + std::to_string(p);
      stores_.push_back(add(name, RoleKind::kStore, [this, lockstep, p, K](std::uint32_t) {
        protocol::StoreConfig c;
        c.partition = p;
        c.partitions = K;
        c.run_id = spec_.run_id;
        c.expect_game_hash = spec_.game_hash;
        c.checkpoint = true;
        // A lockstep store may not lose a step it published (power loss only hits async stores).
        c.checkpoint_sync_seconds = lockstep ? 0.0 : 1.0;
        SimDisk& disk = disks_[static_cast<std::size_t>(p)];
        c.resume = disk.resumable();
        disk.open_log(c.resume ? c.resume->checkpoint.episodes_in_log() : 0);
        auto store = factory_.store(std::move(c));
        store_machines_[static_cast<std::size_t>(p)] = store.get();
        return store;
      }, 0, p));
    }
    for (int i = 0; i < config_.game->num_agents(); ++i) {
      agents_.push_back(add("agent-" + std::to_string(i), RoleKind::kAgent, [this, i](std::uint32_t incarnation) {
        protocol::AgentConfig c;
        c.agent = i;
        c.max_staleness = config_.max_staleness;
        c.incarnation = incarnation;
        c.run_id = spec_.run_id;
        c.expect_game_hash = spec_.game_hash;
        return factory_.agent(std::move(c));
      }));
    }
    for (int w = 0; w < config_.walkers + static_cast<int>(plan_.joins.size()); ++w) add_walker(w);
    monitor_ = add("monitor", RoleKind::kMonitor, [this](std::uint32_t) {
      return std::make_unique<MonitorSink>([this](const wire::EpisodeReport& r) { reports_.received(r); });
    });
    if (plan_.rogue) {
      rogue_ = add(
          "rogue", RoleKind::kMonitor,
          [this](std::uint32_t) {
            return std::make_unique<RogueNode>(spec_, layout_, rng_.split(), Ms(150),
                                               [this] { return !finished_; });
          },
          MaskOf({Topic::kReinforcement, Topic::kTick, Topic::kTransition, Topic::kShard}));
    }
    if (config_.wan_max > Time(0)) {
      Network& net = cluster_.network();
      for (int a = 0; a < net.num_hosts(); ++a) {
        for (int b = a + 1; b < net.num_hosts(); ++b) {
          const Time wan = rng_.between(config_.wan_min, config_.wan_max);  // drawn for every pair, site or not
          if (config_.placement == Placement::kSpread || b >= site_hosts()) net.set_latency(a, b, wan);
        }
      }
    }
    const Time stagger = config_.faults.network ? Ms(50) : Time(0);
    for (int node = 0; node < cluster_.num_nodes(); ++node) {
      if (!is_walker(node) || walker_index(node) < config_.walkers) cluster_.boot(node, rng_.between(Time(0), stagger));
    }
  }

  void add_walker(int w) {
    const std::string id = "walker-" + std::to_string(w);
    const int node = add(id, RoleKind::kWalker, [this, id](std::uint32_t incarnation) {
      protocol::WalkerConfig c;
      c.id = id;
      c.run_id = spec_.run_id;
      c.expect_game_hash = spec_.game_hash;
      c.incarnation = incarnation;
      return factory_.walker(std::move(c));
    });
    walkers_.push_back(node);
    walker_ids_.push_back(id);
    left_.push_back(0);
  }

  bool is_walker(int node) const { return walker_index(node) >= 0; }
  int walker_index(int node) const {
    const auto it = std::find(walkers_.begin(), walkers_.end(), node);
    return it == walkers_.end() ? -1 : static_cast<int>(it - walkers_.begin());
  }

  int node_of(Target target, int index) const {
    switch (target) {
      case Target::kReferee: return referee_;
      case Target::kStore: return stores_[static_cast<std::size_t>(index) % stores_.size()];
      case Target::kAgent: return agents_[static_cast<std::size_t>(index)];
      case Target::kWalker: return walkers_[static_cast<std::size_t>(index)];
    }
    return referee_;
  }

  void planned_losses() {
    if (plan_.losses.empty()) return;
    lost_.assign(plan_.losses.size(), 0);
    cluster_.network().set_loss_rule([this](int, int to, const Payload& payload) {
      for (std::size_t k = 0; k < plan_.losses.size(); ++k) {
        const PlannedLoss& loss = plan_.losses[k];
        if (lost_[k] || protocol::TopicOf(payload) != loss.topic || to != node_of(loss.to, loss.to_index)) continue;
        std::uint64_t a = 0, b = 0;
        Summarize(payload, a, b);
        if (a != loss.number) continue;
        lost_[k] = 1;
        fault(std::string("loses ") + protocol::TopicName(loss.topic) + " " + std::to_string(a), to);
        return true;
      }
      return false;
    });
  }

  void step_crash(const proto::StoreCheckpoint& checkpoint) {
    for (StepCrash& c : plan_.step_crashes) {
      if (c.step != checkpoint.step()) continue;
      const int node = node_of(c.target, c.index);
      c.step = ~0ull;  // once
      if (!cluster_.up(node)) continue;
      ++cluster_.counts().crashes;
      fault("crash after the checkpoint of step " + std::to_string(checkpoint.step()), node);
      cluster_.crash(node, "planned");
      cluster_.boot(node, cluster_.now() + c.down_for);
      plan_.last_fault = std::max(plan_.last_fault, cluster_.now() + c.down_for);
    }
  }

  void fault(const std::string& what, int node) {
    trace_.add({.at = cluster_.now(), .kind = TraceKind::kFault, .node = static_cast<std::uint32_t>(node),
                .incarnation = cluster_.incarnation(node), .text = trace_.text(what)});
  }

  void apply_plan() {
    planned_losses();
    FaultCounts& counts = cluster_.counts();
    for (const PlannedPartition& p : plan_.partitions) {
      cluster_.at(p.from, [this, p, &counts] {
        const int a = node_of(p.a, p.a_index);
        const int b = node_of(p.b, p.b_index);
        Network& net = cluster_.network();
        if (net.host_of(a) == net.host_of(b)) return;
        net.partition(net.host_of(a), net.host_of(b), p.from, p.until);
        ++counts.partitions;
        fault("partition from " + cluster_.name(b) + " for " + std::to_string(Seconds(p.until - p.from)) + " s", a);
      });
    }
    for (const PlannedCrash& c : plan_.crashes) {
      cluster_.at(c.at, [this, c, &counts] {
        const int node = node_of(c.target, c.index);
        if (!cluster_.up(node) || (is_walker(node) && left_[static_cast<std::size_t>(walker_index(node))])) return;
        ++counts.crashes;
        if (c.power_loss) {
          ++counts.power_losses;
          disks_[static_cast<std::size_t>(store_index(node))].power_loss();
        }
        fault(std::string(c.power_loss ? "power loss" : "crash") + ", restart in " +
                  std::to_string(Seconds(c.down_for)) + " s", node);
        cluster_.crash(node, "planned");
        cluster_.boot(node, cluster_.now() + c.down_for);
      });
    }
    for (std::size_t k = 0; k < plan_.joins.size(); ++k) {
      const int node = walkers_[static_cast<std::size_t>(config_.walkers) + k];
      cluster_.at(plan_.joins[k], [this, node, &counts] {
        if (finished_) return;  // nothing to join
        ++counts.joins;
        fault("joins", node);
        cluster_.boot(node, cluster_.now());
      });
    }
    for (const auto& [at, w] : plan_.leaves) {
      const int node = walkers_[static_cast<std::size_t>(w)];
      cluster_.at(at, [this, node, w = w, &counts] {
        if (cluster_.done(node)) return;
        ++counts.leaves;
        left_[static_cast<std::size_t>(w)] = 1;
        fault("leaves", node);
        cluster_.retire(node);
      });
    }
  }

  // ---- hooks ---------------------------------------------------------------

  void fail(const std::string& check, const std::string& message) {
    if (failure_) return;
    failure_ = Failure{check, message, cluster_.now()};
    trace_.add({.at = cluster_.now(), .kind = TraceKind::kCheck, .text = trace_.text(check + ": " + message)});
    cluster_.stop();
  }

  void inspect(int node, const protocol::Delivery* delivery, const protocol::Outbox& out) override {
    const bool from_rogue = delivery != nullptr && rogue_ >= 0 &&
                            NodeOfWriter(delivery->writer) == static_cast<std::uint32_t>(rogue_);
    if (const int p = store_index(node); p >= 0) inspect_store(p, delivery, from_rogue);
    if (from_rogue) {
      // Periodic work (a shard publication, a heartbeat) may ride on any
      // input; an answer to the sample (an action, updates, a step) may not.
      for (const protocol::Effect& e : out.effects) {
        const auto* p = std::get_if<Payload>(&e);
        if (p != nullptr && Answers(protocol::TopicOf(*p))) {
          return fail("other-run", "a " + std::string(protocol::TopicName(protocol::TopicOf(*delivery->payload))) +
                                       " of another run made " + cluster_.name(node) + " publish a " +
                                       protocol::TopicName(protocol::TopicOf(*p)));
        }
      }
    }
    if (const int w = walker_index(node); w >= 0) inspect_walker(walker_ids_[static_cast<std::size_t>(w)], delivery, out);
  }

  void inspect_store(int p, const protocol::Delivery* delivery, bool from_rogue) {
    const auto i = static_cast<std::size_t>(p);
    if (delivery != nullptr && !from_rogue) {
      if (const auto* batch = std::get_if<wire::ReinforcementBatch>(delivery->payload)) {
        batches_[i].delivered(delivery->writer, *batch);
      }
    }
    protocol::StoreMachine* store = store_machines_[i];
    if (store == nullptr) return;
    const std::string name = cluster_.name(stores_[i]);
    const std::uint64_t applied = store->updates_applied();
    if (applied == last_applied_[i]) return;
    if (from_rogue && last_applied_[i] != kUnknown) {
      return fail("other-run", name + " applied " + std::to_string(applied - last_applied_[i]) +
                                   " update(s) on a sample of another run");
    }
    const std::uint64_t own = store->own_dummy_updates();
    if (applied > batches_[i].bound() + own) {
      return fail("applied-twice", name + " applied " + std::to_string(applied) + " updates, but only " +
                                       std::to_string(batches_[i].bound()) +
                                       " distinct valid reinforcements of this run reached it (and it computed " +
                                       std::to_string(own) + " itself)");
    }
    last_applied_[i] = applied;
    if (const ProbabilityTable* table = store->table(); table != nullptr && config_.check_table_every_change) {
      if (std::string why = TableViolation(*table); !why.empty()) fail("table", name + " table: " + why);
    }
  }

  int store_index(int node) const {
    const auto it = std::find(stores_.begin(), stores_.end(), node);
    return it == stores_.end() ? -1 : static_cast<int>(it - stores_.begin());
  }

  void inspect_walker(const std::string& id, const protocol::Delivery* delivery, const protocol::Outbox& out) {
    if (delivery != nullptr) {
      if (const auto* a = std::get_if<wire::WalkerAssignment>(delivery->payload)) assignments_.delivered(id, *a);
    }
    for (const protocol::Effect& e : out.effects) {
      const auto* p = std::get_if<Payload>(&e);
      const auto* batch = p != nullptr ? std::get_if<wire::ReinforcementBatch>(p) : nullptr;
      if (batch == nullptr) continue;
      if (std::string why = assignments_.check_batch(id, *batch); !why.empty()) return fail("assignment", why);
    }
  }

  void on_effect(int node, const protocol::Effect& effect) override {
    if (const auto* write = std::get_if<protocol::CheckpointWrite>(&effect)) {
      const int p = store_index(node);
      if (p < 0) return;
      disks_[static_cast<std::size_t>(p)].execute(*write);
      step_crash(write->latest());
    } else if (const auto* done = std::get_if<protocol::RunFinished>(&effect)) {
      if (node != referee_ || finished_) return;
      finished_ = *done;
      finished_at_ = cluster_.now();
      cluster_.at(cluster_.now() + kDrain, [this] { drain_over(); });
    }
  }

  void on_booted(int node) override {
    if (cluster_.incarnation(node) > 1) ++cluster_.counts().restarts;
    if (const int p = store_index(node); p >= 0) last_applied_[static_cast<std::size_t>(p)] = kUnknown;
    if (const int w = walker_index(node); w >= 0) assignments_.reset(walker_ids_[static_cast<std::size_t>(w)]);
  }

  // Once every role is done, what is still in flight (the last reports to
  // the monitor) lands, then the schedule ends.
  void on_finished(int) override {
    if (finished_ && all_finished() && !ending_) {
      ending_ = true;
      cluster_.at(cluster_.now() + Sec(1), [this] { cluster_.stop(); });
    }
  }

  void on_role_error(int node, RoleError error, const std::string& what) override {
    switch (error) {
      case RoleError::kRuntimeFailure:
        // Exit 3: the supervisor restarts it.
        cluster_.crash(node, std::string("runtime failure: ") + what);
        cluster_.boot(node, cluster_.now() + kSupervisorRestart);
        return;
      case RoleError::kUsageError:
        return fail("usage-error", cluster_.name(node) + " refused: " + what);
      case RoleError::kInternal:
        return fail("internal-error", cluster_.name(node) + ": " + what);
    }
  }

  // The roles that must finish: all but the monitor, the rogue and walkers that left.
  std::vector<int> unfinished() const {
    std::vector<int> out;
    for (int node = 0; node < cluster_.num_nodes(); ++node) {
      if (node == monitor_ || node == rogue_) continue;
      if (const int w = walker_index(node); w >= 0) {
        if (left_[static_cast<std::size_t>(w)] || (w >= config_.walkers && cluster_.incarnation(node) == 0)) continue;
      }
      if (!cluster_.done(node)) out.push_back(node);
    }
    return out;
  }
  bool all_finished() const { return unfinished().empty(); }

  void drain_over() {
    std::string names;
    for (int node : unfinished()) names += (names.empty() ? "" : ", ") + cluster_.name(node);
    if (!names.empty()) fail("liveness", names + " did not finish within " + std::to_string(Seconds(kDrain)) +
                                             " s of the run's end");
  }

  // ---- the end ------------------------------------------------------------

  void end_checks() {
    if (!finished_) {
      const std::string after = " (last fault at " + std::to_string(Seconds(plan_.last_fault)) + " s)";
      if (cluster_.idle()) return fail("liveness", "nothing left to happen and the run is not over" + after);
      return fail("liveness", "the run did not end by " + std::to_string(Seconds(liveness_deadline_)) + " s" + after);
    }
    if (finished_at_ > liveness_deadline_) {
      return fail("liveness", "the run ended at " + std::to_string(Seconds(finished_at_)) + " s, after its bound " +
                                  std::to_string(Seconds(liveness_deadline_)) + " s");
    }
    if (!all_finished()) return drain_over();
    if (std::string why = reports_.check(config_.config.episodes); !why.empty()) return fail("reports", why);
    if (config_.mode == RunMode::kLockstep) {
      if (finished_->table_sha256 != reference_.table_sha256) {
        return fail("end-state", "table " + finished_->table_sha256.substr(0, 16) + ", in process " +
                                     reference_.table_sha256.substr(0, 16));
      }
      if (std::string why = MetricsMismatch(finished_->episodes, reference_.episodes, config_.game->num_agents());
          !why.empty()) {
        return fail("end-state", why);
      }
    } else {
      if (static_cast<int>(finished_->episodes.size()) != config_.config.episodes) {
        return fail("end-state", "the referee finished with " + std::to_string(finished_->episodes.size()) +
                                     " episodes of " + std::to_string(config_.config.episodes));
      }
      for (protocol::StoreMachine* store : store_machines_) {
        if (store == nullptr || store->table() == nullptr) return fail("end-state", "no store table");
        if (std::string why = TableViolation(*store->table()); !why.empty()) return fail("end-state", why);
      }
    }
  }

  ScheduleResult result() {
    if (!failure_) end_checks();
    ScheduleResult r;
    r.seed = seed_;
    r.passed = !failure_;
    r.faults = cluster_.counts();
    r.faults.rogue = rogue_sent();
    r.simulated = cluster_.now();
    r.events = cluster_.events();
    for (int node : stores_) r.store_busy = std::max(r.store_busy, cluster_.busy(node));
    r.referee_busy.add(cluster_.busy(referee_));
    for (int node : stores_) r.stores_busy.add(cluster_.busy(node));
    for (int node : agents_) r.agents_busy.add(cluster_.busy(node));
    for (int node : walkers_) {
      if (cluster_.incarnation(node) > 0) r.walkers_busy.add(cluster_.busy(node));
    }
    r.finished_at = finished_at_;
    if (finished_) {
      r.table_sha256 = finished_->table_sha256;
      for (const EpisodeMetrics& m : finished_->episodes) r.steps += static_cast<std::uint64_t>(m.steps);
    }
    for (std::size_t p = 0; p < stores_.size(); ++p) {
      protocol::StoreMachine* store = store_machines_[p];
      if (store == nullptr || !(cluster_.up(stores_[p]) || cluster_.done(stores_[p]))) continue;
      r.store_applied += store->updates_applied();
      r.store_own_dummy_updates += store->own_dummy_updates();
    }
    for (int node : walkers_) {
      const auto* walker = dynamic_cast<const protocol::WalkerMachine*>(cluster_.role(node));
      if (walker == nullptr) continue;
      r.walker_updates += walker->reinforcements_sent();
      r.walker_updates_off_home += walker->reinforcements_off_home();
    }
    if (failure_) {
      r.check = failure_->check;
      r.message = failure_->message;
      r.failed_at = failure_->at;
    }
    if (failure_ || config_.keep_trace) r.trace = trace_.format(cluster_.names());
    return r;
  }

  std::uint64_t rogue_sent() {
    if (rogue_ < 0 || cluster_.role(rogue_) == nullptr) return 0;
    return static_cast<RogueNode*>(cluster_.role(rogue_))->sent();
  }

  struct Failure {
    std::string check;
    std::string message;
    Time at;
  };
  static constexpr std::uint64_t kUnknown = ~0ull;

  const SimConfig& config_;
  const Reference& reference_;
  RoleFactory default_factory_;
  const RoleFactory& factory_;
  std::uint64_t seed_;
  SimRng rng_;
  protocol::RunSpec spec_;
  ProbabilityTable layout_;
  FaultPlan plan_;
  Trace trace_;
  Cluster cluster_;
  std::vector<SimDisk> disks_;              // per store partition
  std::vector<BatchLedger> batches_;        // per store partition
  AssignmentLedger assignments_;
  ReportLedger reports_;
  int referee_ = -1;
  std::vector<int> stores_;                 // by partition
  int monitor_ = -1;
  int rogue_ = -1;
  int placed_ = 0;
  std::vector<int> agents_;
  std::vector<int> walkers_;
  std::vector<std::string> walker_ids_;
  std::vector<std::uint8_t> left_;
  std::vector<std::uint8_t> lost_;  // by planned loss: happened
  std::vector<protocol::StoreMachine*> store_machines_;  // each partition's current incarnation
  std::vector<std::uint64_t> last_applied_;
  std::optional<protocol::RunFinished> finished_;
  Time finished_at_{0};
  bool ending_ = false;
  Time liveness_deadline_{0};
  std::optional<Failure> failure_;
};

}  // namespace

Reference RunReference(const SimConfig& config) {
  TrainRequest request;
  request.game = config.game;
  request.config = config.config;
  request.seed = config.seed;
  request.runs = 1;
  request.threads = 1;
  request.track_nash = false;
  RunOutcome outcome = RunOne(request, 0);
  Reference reference;
  reference.table_sha256 = outcome.table_sha256;
  for (const EpisodeMetrics& m : outcome.episodes) reference.steps += static_cast<std::uint64_t>(m.steps);
  reference.episodes = std::move(outcome.episodes);
  return reference;
}

std::string ScheduleResult::report() const {
  char head[96];
  std::snprintf(head, sizeof head, "seed %llu: check %s failed at %.6f s: ", static_cast<unsigned long long>(seed),
                check.c_str(), Seconds(failed_at));
  std::string out = passed ? "seed " + std::to_string(seed) + ": passed\n" : head + message + "\n";
  if (!trace.empty()) out += passed ? "trace:\n" : "last events:\n";
  for (const std::string& line : trace) out += "  " + line + "\n";
  return out;
}

ScheduleResult RunSchedule(const SimConfig& config, const Reference& reference, std::uint64_t schedule_seed) {
  Schedule schedule(config, reference, schedule_seed);
  return schedule.run();
}

}  // namespace lamas::sim
