#include "common/net/referee.hpp"

#include <unistd.h>

#include <iostream>
#include <map>
#include <set>
#include <utility>

#include "common/algorithms/la_learner.hpp"
#include "common/core/error.hpp"
#include "common/eval/nash_path.hpp"
#include "common/experiments/progress.hpp"
#include "common/experiments/train_outputs.hpp"
#include "common/net/net_node.hpp"
#include "common/protocol/referee_report.hpp"
#include "common/protocol/stall_notice.hpp"
#include "common/protocol/step_rules.hpp"
#include "common/protocol/table_replica.hpp"
#include "common/persistence/checkpoint.hpp"

namespace lamas::protocol {}
namespace lamas::net {
using namespace lamas::protocol;  // NOLINT: the roles are built on the protocol core
namespace {

using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;

double Micros(Clock::duration d) { return std::chrono::duration<double, std::micro>(d).count(); }

// Walkers that hold groups, as the assigner (the store) last published them.
// Only the newest store's assignments count: a restarted store numbers its
// epochs from what the walkers report, possibly below an epoch its dead
// predecessor published, and it knows nothing of walkers that died with it.
class WalkerPresence {
 public:
  void on_assignment(const dds::Sample<wire::WalkerAssignment>& sample, std::uint64_t run_id) {
    if (!sample.valid || sample.data.run_id() != run_id) return;
    if (!(sample.publication == store_)) {
      if (!stores_.insert(sample.publication).second) return;  // an earlier store's leftover
      store_ = sample.publication;
      latest_.clear();
      epoch_ = 0;
    }
    const wire::WalkerAssignment& a = sample.data;
    latest_[a.walker().to_string()] = {a.epoch(), !a.dummy_states().empty()};
    epoch_ = std::max(epoch_, a.epoch());
  }
  int count() const {
    int n = 0;
    for (const auto& [walker, entry] : latest_) n += entry.first == epoch_ && entry.second ? 1 : 0;
    return n;
  }

 private:
  std::map<std::string, std::pair<std::uint64_t, bool>> latest_;
  std::uint64_t epoch_ = 0;
  eprosima::fastdds::dds::InstanceHandle_t store_;
  std::set<eprosima::fastdds::dds::InstanceHandle_t> stores_;
};

class RefereeSession {
 public:
  RefereeSession(const RefereeOptions& options, NetNode& node, RunSpec spec)
      : options_(options),
        spec_(std::move(spec)),
        game_spec_(node.game_spec),
        ticks_(node.tick),
        transitions_(node.transition),
        reports_(node.episode_report),
        actions_(node.action),
        shards_(node.shard),
        stats_(node.store_stats),
        assignments_(node.assignment),
        replica_(spec_),
        layout_(spec_),
        joint_(spec_.game->num_agents(), -1),
        heard_(spec_.game->num_agents()) {
    for (const dds::ReaderBase* r : std::initializer_list<const dds::ReaderBase*>{
             &actions_, &shards_, &stats_, &assignments_}) {
      loop_.attach(*r);
    }
  }

  RunEnd run(StopSource& stop) {
    StopScope scope(stop, loop_);
    const Clock::time_point wall_start = Clock::now();
    game_spec_.write(ToGameSpec(spec_));
    if (!await_start()) return RunEnd::kStopped;
    ProgressBar progress("episodes", spec_.config.episodes, options_.progress);
    const Clock::time_point loop_start = Clock::now();
    for (int e = first_episode_; e < spec_.config.episodes; ++e) {
      if (!play_episode(e)) return RunEnd::kStopped;
      progress.advance();
    }
    if (spec_.mode == RunMode::kAsync && !await([&] { return replica_.at_version(kFinalVersion); },
                                                "the store's final table")) {
      return RunEnd::kStopped;
    }
    figures_.loop_seconds = std::chrono::duration<double>(Clock::now() - loop_start).count();
    await_final_stats(spec_.mode == RunMode::kLockstep ? step_ : kFinalVersion);
    figures_.steps = step_;
    figures_.wait_walkers = options_.wait_walkers;
    finish(std::chrono::duration<double>(Clock::now() - wall_start).count());
    Flush(reports_, milliseconds(2000));
    return RunEnd::kFinished;
  }

  // Continues the run of the store's checkpoint `c` (of this run, lockstep).
  void resume(const proto::StoreCheckpoint& c) {
    step_ = c.step();
    first_episode_ = static_cast<int>(c.episode());
    for (const proto::EpisodeRecord& r : c.episodes()) {
      episodes_.push_back(FromRecord(r));
      nash_.push_back(0);  // not recorded: judged only from the resumed episodes on
    }
    resumed_metrics_ = FromRecord(c.current_episode());
    resumed_metrics_->steps = static_cast<int>(c.episode_step());
    resumed_state_ = c.old_state();
    figures_.resumed_at_step = static_cast<std::int64_t>(step_);
    std::cerr << "lamas-referee: resuming run " << spec_.run_id << " at step " << step_ << " (episode "
              << first_episode_ << ", step " << c.episode_step() << " of it) from "
              << options_.resume_from << std::endl;
  }

 private:
  EpisodeMetrics FromRecord(const proto::EpisodeRecord& r) const {
    EpisodeMetrics m;
    m.steps = static_cast<int>(r.steps());
    for (int i = 0; i < r.reward_size() && i < spec_.game->num_agents(); ++i) m.reward[i] = r.reward(i);
    m.collisions = static_cast<int>(r.collisions());
    m.start_entropy = r.start_entropy();
    m.general_entropy = r.general_entropy();
    m.la_updates = r.la_updates();
    return m;
  }

  // Lockstep versions only grow within one store; a store that comes back
  // behind the run lost steps the agents and walkers already built on.
  void check_not_behind(const wire::AutomatonShard& shard) const {
    if (spec_.mode != RunMode::kLockstep || shard.run_id() != spec_.run_id || !replica_.complete() ||
        shard.version() >= replica_.min_version()) {
      return;
    }
    throw UsageError("the store came back at step " + std::to_string(shard.version()) +
                     ", behind the run's step " + std::to_string(replica_.min_version()) +
                     " (its checkpoint is older than what it had published): lockstep recovery needs "
                     "the store to checkpoint every step (--checkpoint-every-steps 1)");
  }

  // Takes everything the referee reads except actions of a step it is not collecting.
  void take_common() {
    for (const wire::AutomatonShard& shard : shards_.take()) {
      check_not_behind(shard);
      replica_.apply(shard);
    }
    for (const wire::StoreStats& stats : stats_.take()) {
      if (stats.run_id() != spec_.run_id) continue;
      figures_.store = stats;
      figures_.store_peak_updates_per_second =
          std::max(figures_.store_peak_updates_per_second, stats.updates_per_second());
    }
    for (const auto& sample : assignments_.take_samples()) walkers_.on_assignment(sample, spec_.run_id);
    const int walkers = walkers_.count();
    figures_.walkers_max = std::max(figures_.walkers_max, walkers);
    if (walkers > 0) {
      ever_walkers_ = true;
      last_walkers_ = Clock::now();
    }
  }

  // Waits (taking samples) until `done()`; false when stopped. Throws after
  // the startup timeout when `what` never happens.
  template <class Done>
  bool await(Done done, const std::string& what) {
    const Clock::time_point deadline = Clock::now() + std::chrono::seconds(options_.startup_timeout_s);
    for (;;) {
      take_common();
      actions_.take();
      if (done()) return true;
      if (Clock::now() > deadline) {
        throw UsageError("timed out after " + std::to_string(options_.startup_timeout_s) +
                         " s waiting for " + what + " on domain " +
                         std::to_string(options_.node.domain));
      }
      if (loop_.wait(milliseconds(50)).stopped) return false;
    }
  }

  // The store's counters as of the final table (best effort: at most 2 s).
  void await_final_stats(std::uint64_t version) {
    const Clock::time_point deadline = Clock::now() + milliseconds(2000);
    while (figures_.store.version() != version && Clock::now() < deadline) {
      if (loop_.wait(milliseconds(50)).stopped) return;
      take_common();
      actions_.take();
    }
  }

  bool await_start() {
    const int n = spec_.game->num_agents();
    const int walkers = spec_.dummy_groups > 0 ? std::min(options_.wait_walkers, spec_.dummy_groups) : 0;
    return await([&] { return replica_.at_version(step_); },
                 "the automata store at version " + std::to_string(step_)) &&
           await([&] { return actions_.wait_for_writers(n, milliseconds(0)); },
                 std::to_string(n) + " agent(s)") &&
           await([&] { return walkers_.count() >= walkers; }, std::to_string(walkers) + " walker(s)");
  }

  bool dummies_may_act() const {
    if (spec_.dummy_groups == 0) return false;
    if (walkers_.count() > 0) return true;
    return ever_walkers_ &&
           std::chrono::duration<double>(Clock::now() - last_walkers_).count() < options_.walker_grace_s;
  }

  bool play_episode(int episode) {
    EpisodeMetrics metrics;
    StateId state = EpisodeStart(spec_, step_);
    if (resumed_metrics_) {  // the first episode of a resumed run goes on where it was
      metrics = *resumed_metrics_;
      state = resumed_state_;
      resumed_metrics_.reset();
    }
    while (metrics.steps < spec_.config.max_steps && !spec_.game->is_terminal(state)) {
      wire::Tick tick;
      tick.run_id(spec_.run_id);
      tick.episode(static_cast<std::uint32_t>(episode));
      tick.episode_step(static_cast<std::uint32_t>(metrics.steps));
      tick.step(step_);
      tick.old_state(state);
      tick.dummies_act(dummies_may_act());
      const std::optional<ActorMove> move = play_step(tick);
      if (!move) return false;
      ++metrics.steps;
      for (int i = 0; i < spec_.game->num_agents(); ++i) metrics.reward[i] += move->outcome.reward[i];
      metrics.collisions += move->outcome.collision ? 1 : 0;
      metrics.la_updates += static_cast<std::int64_t>(
          spec_.game->num_agents() * (1 + layout_.acting(state, tick_.dummies_act()).size()));
      figures_.entropy_only_steps += spec_.dummy_groups > 0 && !tick_.dummies_act() ? 1 : 0;
      metrics.la_updates -= std::exchange(la_overcount_, 0);
      figures_.entropy_only_steps += std::exchange(dummies_dropped_, 0);
      state = move->outcome.next;
      ++step_;
    }
    end_episode(episode, metrics);
    return true;
  }

  // One step; nullopt when stopped. Lockstep pipelines one step: Tick(t + 1)
  // goes out with Transition(t), before step t's table is applied, so agents
  // and walkers hold it when table t + 1 arrives (one DDS hop less per step;
  // they still act only on table t + 1). An episode's last step is awaited:
  // the episode is judged on its table.
  std::optional<ActorMove> play_step(const wire::Tick& tick) {
    tick_ = tick;
    std::fill(joint_.begin(), joint_.end(), -1);
    const Clock::time_point start = Clock::now();
    ticks_.write(tick_);
    Clock::time_point sent = start;
    std::optional<Clock::time_point> table_ready;  // since when agents could answer
    std::optional<Clock::time_point> first_retick;
    if (!pending_) table_ready = start;
    int missing = spec_.game->num_agents();
    bool reported = false;
    while (missing > 0) {
      if (loop_.wait(milliseconds(options_.retick_ms)).stopped) return std::nullopt;
      take_common();
      missing -= take_actions();
      if (settle_pending()) table_ready = Clock::now();
      if (missing == 0) break;
      if (table_ready) {
        reported |= report_missing_agents(*table_ready, reported, [&](int i) { return joint_[i] < 0; }, "no action");
      } else if (first_retick) {
        reported |= report_missing_agents(start, reported, [&](int i) { return heard_[i] < *first_retick; },
                                          "no answer to the re-announced step");
      }
      if (Clock::now() - sent >= milliseconds(options_.retick_ms)) {
        if (!first_retick) first_retick = Clock::now();
        if (pending_) re_announce_pending();
        ticks_.write(tick_);
        sent = Clock::now();
      }
    }
    if (reported) {
      std::cerr << "lamas-referee: step " << tick_.step() << ": every agent answered after "
                << std::chrono::duration<double>(Clock::now() - start).count() << " s; going on" << std::endl;
    }
    figures_.round_trip_us.push_back(Micros(Clock::now() - start));
    const ActorMove move = RealTransition(spec_, tick_.step(), tick_.old_state(), joint_);
    const wire::Transition transition = ToTransition(spec_, tick_.episode(), tick_.step(), move);
    transitions_.write(transition);
    if (spec_.mode == RunMode::kLockstep) {
      pending_ = Pending{tick_, transition, start, false};
      const bool ends = spec_.game->is_terminal(move.outcome.next) ||
                        static_cast<int>(tick_.episode_step()) + 1 >= spec_.config.max_steps;
      if (ends && !await_applied()) return std::nullopt;
    }
    return move;
  }

  // The pending step's table is out: true (and the step is settled) once.
  bool settle_pending() {
    if (!pending_ || !replica_.at_version(pending_->tick.step() + 1)) return false;
    figures_.step_us.push_back(Micros(Clock::now() - pending_->started));
    pending_.reset();
    return true;
  }

  // The pending step stalls: with no walker for walker_grace_s it goes on
  // without its dummies (the store then expects only the agents' updates),
  // and its Tick and Transition are announced again (a restarted store needs
  // them; live agents answer the Tick, which shows who is missing).
  void re_announce_pending() {
    if (!pending_->reported && Clock::now() - pending_->started >= kStallNotice) {
      pending_->reported = true;
      std::cerr << "lamas-referee: step " << pending_->tick.step() << ": waiting for the store's table at version "
                << pending_->tick.step() + 1 << " (replica " << replica_.describe() << ", " << walkers_.count()
                << " walker(s) assigned)" << std::endl;
    }
    if (pending_->tick.dummies_act() && !dummies_may_act()) {
      std::cerr << "lamas-referee: no walker for " << options_.walker_grace_s << " s; step "
                << pending_->tick.step() << " goes on without dummies (entropy only)\n";
      pending_->tick.dummies_act(false);
      ++dummies_dropped_;
      la_overcount_ += static_cast<std::int64_t>(
          spec_.game->num_agents() * layout_.acting(pending_->tick.old_state(), true).size());
    }
    ticks_.write(pending_->tick);
    transitions_.write(pending_->transition);
  }

  // After agent_timeout_s names the agents `missing` selects (once per step);
  // after agent_give_up_s stops the run. True when it reported.
  template <class Missing>
  bool report_missing_agents(Clock::time_point start, bool reported, Missing missing, const char* what) {
    const double waited = std::chrono::duration<double>(Clock::now() - start).count();
    if (waited < options_.agent_timeout_s) return false;
    std::string names;
    for (int i = 0; i < static_cast<int>(joint_.size()); ++i) {
      if (missing(i)) names += (names.empty() ? "agent " : ", agent ") + std::to_string(i);
    }
    if (names.empty()) return false;
    if (waited >= options_.agent_give_up_s) {
      throw UsageError("step " + std::to_string(tick_.step()) + ": no action from " + names + " for " +
                       std::to_string(static_cast<int>(waited)) + " s; giving up");
    }
    if (reported) return false;
    ++figures_.agent_waits;
    std::cerr << "lamas-referee: step " << tick_.step() << ": waiting for " << names << " (" << what
              << " for " << options_.agent_timeout_s << " s; giving up after " << options_.agent_give_up_s
              << " s)" << std::endl;
    return true;
  }

  // Live agents answer every re-announcement of the step, so one that stays
  // silent through them is the one missing.
  void note_actions() {
    const Clock::time_point now = Clock::now();
    for (const wire::AgentAction& a : actions_.take()) {
      if (a.run_id() == spec_.run_id && answers_announced(a) && a.agent() < heard_.size()) heard_[a.agent()] = now;
    }
  }

  bool answers_announced(const wire::AgentAction& a) const {
    return a.step() == tick_.step() || (pending_ && a.step() == pending_->tick.step());
  }

  // Returns how many agents' actions for the current step were new.
  int take_actions() {
    int fresh = 0;
    for (const wire::AgentAction& a : actions_.take()) {
      if (a.run_id() != spec_.run_id || !answers_announced(a)) continue;
      const auto agent = static_cast<int>(a.agent());
      if (agent < static_cast<int>(heard_.size())) heard_[agent] = Clock::now();
      if (a.step() != tick_.step()) continue;  // an answer to the re-announced pending step
      if (agent >= static_cast<int>(joint_.size()) || joint_[agent] >= 0) continue;
      if (a.action() >= spec_.game->num_actions(tick_.old_state(), agent)) continue;
      joint_[agent] = a.action();
      ++fresh;
    }
    return fresh;
  }

  // Lockstep: waits for the pending step's table, re-announcing the step when
  // it stalls.
  bool await_applied() {
    const Clock::time_point start = Clock::now();
    Clock::time_point sent = start;
    std::optional<Clock::time_point> first_retick;
    const std::uint64_t step = pending_->tick.step();
    bool reported = false;
    while (!settle_pending()) {
      if (loop_.wait(milliseconds(options_.retick_ms)).stopped) return false;
      take_common();
      note_actions();
      if (settle_pending()) break;
      if (first_retick) {
        reported |= report_missing_agents(
            start, reported, [&](int i) { return heard_[i] < *first_retick; }, "no answer to the re-announced step");
      }
      if (Clock::now() - sent < milliseconds(options_.retick_ms)) continue;
      if (!first_retick) first_retick = Clock::now();
      re_announce_pending();
      sent = Clock::now();
    }
    if (reported) {
      std::cerr << "lamas-referee: step " << step << " applied after "
                << std::chrono::duration<double>(Clock::now() - start).count() << " s; going on" << std::endl;
    }
    return true;
  }

  void end_episode(int episode, EpisodeMetrics& metrics) {
    const ProbabilityTable& table = replica_.table();
    const AutomatonId start = table.automaton(spec_.game->start_state(), 0);
    metrics.start_entropy = start == kNoAutomaton ? 0.0 : table.entropy(start);
    metrics.general_entropy = table.mean_entropy();
    if (options_.track_nash) nash_.push_back(FollowsNashPath(*spec_.game, GreedyPolicy(*spec_.game, table)));
    wire::EpisodeReport report;
    report.run_id(spec_.run_id);
    report.episode(static_cast<std::uint32_t>(episode));
    report.steps(static_cast<std::uint32_t>(metrics.steps));
    for (int i = 0; i < spec_.game->num_agents(); ++i) report.rewards().push_back(metrics.reward[i]);
    report.collisions(static_cast<std::uint32_t>(metrics.collisions));
    report.start_entropy(metrics.start_entropy);
    report.general_entropy(metrics.general_entropy);
    report.la_updates(metrics.la_updates);
    reports_.write(report);
    episodes_.push_back(metrics);
  }

  void finish(double wall_seconds) {
    RunOutcome outcome = FinishOutcome(*spec_.game, std::move(episodes_), std::move(nash_), replica_.table());
    const TrainReport report = MakeTrainReport(spec_, std::move(outcome), wall_seconds, options_.track_nash);
    const std::string extra = NetFiguresJson(spec_, figures_);
    if (!options_.out.empty()) WriteTrainOutputs(options_.out, report, extra);
    if (options_.json) std::cout << SummaryJson(report, extra) << std::endl;
  }

  const RefereeOptions& options_;
  RunSpec spec_;
  dds::Writer<wire::GameSpec> game_spec_;
  dds::Writer<wire::Tick> ticks_;
  dds::Writer<wire::Transition> transitions_;
  dds::Writer<wire::EpisodeReport> reports_;
  dds::Reader<wire::AgentAction> actions_;
  dds::Reader<wire::AutomatonShard> shards_;
  dds::Reader<wire::StoreStats> stats_;
  dds::Reader<wire::WalkerAssignment> assignments_;
  dds::WaitSetLoop loop_;
  TableReplica replica_;
  DummyLayout layout_;
  WalkerPresence walkers_;
  bool ever_walkers_ = false;
  Clock::time_point last_walkers_ = Clock::now();
  wire::Tick tick_;
  // Lockstep: the step whose transition is out but whose table is not yet seen.
  struct Pending {
    wire::Tick tick;
    wire::Transition transition;
    Clock::time_point started;
    bool reported = false;
  };
  std::optional<Pending> pending_;
  // Pending steps switched to entropy only after play_episode counted them.
  int dummies_dropped_ = 0;
  std::int64_t la_overcount_ = 0;
  std::vector<int> joint_;
  std::vector<Clock::time_point> heard_;  // per agent: its last action for the current step
  std::uint64_t step_ = 0;
  int first_episode_ = 0;
  std::optional<EpisodeMetrics> resumed_metrics_;
  StateId resumed_state_ = kNoState;
  std::vector<EpisodeMetrics> episodes_;
  std::vector<std::uint8_t> nash_;
  NetFigures figures_;
};

}  // namespace

void AddRefereeFlags(CLI::App& app, RefereeOptions& options) {
  AddNodeFlags(app, options.node);
  app.add_option("--run-id", options.run_id, "the run's identifier (0: a fresh one)");
  app.add_option("--wait-walkers", options.wait_walkers, "walkers that must hold groups before step 0")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  app.add_option("--walker-grace", options.walker_grace_s,
                 "seconds without any walker before a step goes on entropy-only")
      ->capture_default_str();
  app.add_option("--retick-ms", options.retick_ms, "re-announce a stalled step this often")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app.add_option("--startup-timeout", options.startup_timeout_s,
                 "seconds to wait for the store, the agents and the walkers")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app.add_option("--out", options.out, "write episodes.csv, summary.json, policy.txt/.tsv here");
  app.add_flag("--json", options.json, "print the summary as one JSON object on stdout");
  app.add_flag("!--no-track-nash", options.track_nash,
               "skip judging the greedy policy after every episode (faster for big games)");
  app.add_option("--resume-from", options.resume_from,
                 "the store's checkpoint: when it exists, continue the run it holds (lockstep)");
  app.add_option("--agent-timeout", options.agent_timeout_s,
                 "seconds without an agent's action before it is reported missing")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app.add_option("--agent-give-up", options.agent_give_up_s,
                 "seconds without an agent's action before the run stops")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
}

Referee::Referee(RefereeOptions options, StopSource& stop) : options_(std::move(options)), stop_(stop) {}

namespace {

// The store's checkpoint of this run's game, seed and algorithm, or nullopt
// when there is none (a fresh run). Throws UsageError when there is one this
// referee cannot continue; the file is never touched.
std::optional<proto::StoreCheckpoint> FindResumable(const RefereeOptions& o, const RunSpec& spec) {
  if (o.resume_from.empty()) return std::nullopt;
  const auto exists = [](const std::string& p) { return ::access(p.c_str(), F_OK) == 0; };
  if (!exists(o.resume_from) && !exists(BackupPathFor(o.resume_from))) return std::nullopt;
  const std::string leave = "; the checkpoint is left as it is";
  if (spec.mode != RunMode::kLockstep) {
    throw UsageError("cannot resume the async run of " + o.resume_from +
                     ": only lockstep runs resume at the store's position" + leave);
  }
  std::string why;
  std::optional<proto::StoreCheckpoint> found =
      LoadLatestCheckpoint(o.resume_from, &why, [&](const proto::StoreCheckpoint& c) -> std::string {
        if (c.game_hash() != spec.game_hash) return "it holds another game (" + c.game_hash().substr(0, 12) + ")";
        if (c.seed() != spec.seed) return "it holds seed " + std::to_string(c.seed());
        return RefuseRunConfig(c, spec.config);
      });
  if (!found) throw UsageError("cannot resume: " + why + leave);
  if (!why.empty()) std::cerr << "lamas-referee: " << why << std::endl;
  return found;
}

}  // namespace

RunEnd Referee::run() {
  RunSpec probe = MakeRunSpec(options_.game, options_.config, options_.seed, options_.mode, 1);
  const std::optional<proto::StoreCheckpoint> resumable = FindResumable(options_, probe);
  if (resumable) options_.run_id = resumable->run_id();
  if (options_.run_id == 0) options_.run_id = FreshRunId();
  RunSpec spec = MakeRunSpec(options_.game, options_.config, options_.seed, options_.mode, options_.run_id);
  NetNode node(options_.node);
  RefereeSession session(options_, node, std::move(spec));
  if (resumable) session.resume(*resumable);
  return session.run(stop_);
}

}  // namespace lamas::net
