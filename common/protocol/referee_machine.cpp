// The referee (machines.hpp): owns the game and the run. It publishes GameSpec
// and then plays the episodes with the EpisodeDriver that `lamas train` plays
// with (common/algorithms/episode_driver.hpp): a step is a Tick to everyone,
// the real agents' actions back, the transition drawn with u(step,
// kTransition, actor 0) (step_rules.hpp), the driver advanced; an episode ends
// on the driver's rule and is judged on the table after its last step.
//   lockstep  step t + 1 is played only on the whole table at version t + 1,
//             i.e. after every update of step t; its Tick goes out in
//             Transition(t) (FoldNextTicks, role.hpp), ahead of that table
//             (agents and walkers hold it until the table arrives), except
//             after an episode's last step, whose table the episode is judged on
//   async     steps follow one another as soon as the actions are in; the run
//             ends on the store's final table
// A stalled step is announced again every `retick`; an agent that does not
// answer is reported after agent_timeout and the run fails (RuntimeFailure)
// after agent_give_up. Step 0 waits for wait_walkers walkers, or (0, the
// default) for start_grace, so that the walkers present take part from the
// start. Lockstep dummies always act (the store computes the groups no walker
// holds); async steps go on without dummies (entropy only) after walker_grace
// with no walker. Configured with the store's checkpoint (`resume`; over
// several partitions partition 0's, possibly with the step it holds and that
// step's Transition), a lockstep referee continues that run at its position.
#include <algorithm>
#include <cstdio>
#include <deque>
#include <map>
#include <optional>
#include <set>

#include "common/algorithms/episode_driver.hpp"
#include "common/algorithms/la_learner.hpp"
#include "common/eval/nash_path.hpp"
#include "common/core/error.hpp"
#include "common/protocol/machines.hpp"
#include "common/protocol/referee_report.hpp"
#include "common/protocol/report_history.hpp"
#include "common/protocol/resume_replay.hpp"
#include "common/protocol/run_position.hpp"
#include "common/protocol/spec_gate.hpp"
#include "common/protocol/stall_notice.hpp"
#include "common/protocol/step_rules.hpp"
#include "common/protocol/table_replica.hpp"

namespace lamas::protocol {
namespace {

double Micros(Time t) { return std::chrono::duration<double, std::micro>(t).count(); }
double Secs(Time t) { return std::chrono::duration<double>(t).count(); }
// "0.5", "2", "120": seconds as a person writes them.
std::string SecondsText(Time t) {
  char text[32];
  std::snprintf(text, sizeof(text), "%g", Secs(t));
  return text;
}

// Walkers that hold groups, as the assigner (the store) last published them.
// Only the newest store's assignments count: a restarted store numbers its
// epochs from what the walkers report, possibly below an epoch its dead
// predecessor published, and it knows nothing of walkers that died with it.
class WalkerPresence {
 public:
  void on_assignment(const wire::WalkerAssignment& a, WriterId writer) {
    if (writer != store_) {
      if (!stores_.insert(writer).second) return;  // an earlier store's leftover
      store_ = writer;
      latest_.clear();
      epoch_ = 0;
    }
    latest_[a.walker().to_string()] = {a.epoch(), !a.dummy_states().empty()};
    epoch_ = std::max(epoch_, a.epoch());
    if (!a.dummy_states().empty()) took_part_.insert(a.walker().to_string());
  }
  // Distinct walkers that held groups at some time in the run.
  int took_part() const { return static_cast<int>(took_part_.size()); }
  int count() const {
    int n = 0;
    for (const auto& [walker, entry] : latest_) n += entry.first == epoch_ && entry.second ? 1 : 0;
    return n;
  }

 private:
  std::map<std::string, std::pair<std::uint64_t, bool>> latest_;
  std::uint64_t epoch_ = 0;
  WriterId store_ = 0;
  std::set<WriterId> stores_;
  std::set<std::string> took_part_;
};

enum class Phase { kStarting, kCollecting, kAwaitingTable, kFinalTable, kFinalStats, kDone };

}  // namespace

std::string ResumeRefusal(const proto::StoreCheckpoint& c, const RunSpec& spec) {
  if (spec.mode != RunMode::kLockstep) return "only lockstep runs resume at the store's position";
  if (c.game_hash() != spec.game_hash) return "it holds another game (" + c.game_hash().substr(0, 12) + ")";
  if (c.seed() != spec.seed) return "it holds seed " + std::to_string(c.seed());
  const int partitions = std::max(1, static_cast<int>(c.partitions()));
  if (partitions != spec.partitions) {
    return "it is of a run over " + std::to_string(partitions) + " store partition(s), not " +
           std::to_string(spec.partitions);
  }
  if (c.partition() != 0) {
    return "it is store partition " + PartitionText({static_cast<int>(c.partition()), partitions}) +
           "'s; the run position is in partition 0's";
  }
  if (std::string why = MissingRunPosition(c, spec); !why.empty()) return why;
  return RefuseRunConfig(c, spec.config);
}

class RefereeMachine::Impl {
 public:
  Impl(RefereeMachine& self, RefereeConfig config)
      : self_(self),
        config_(std::move(config)),
        spec_(config_.spec),
        rng_(spec_.rng()),
        driver_(*spec_.game, spec_.config, rng_),
        replica_(spec_),
        layout_(spec_),
        joint_(spec_.game->num_agents(), -1),
        heard_(spec_.game->num_agents(), Time::min()) {
    LAMAS_CHECK(spec_.run_id != 0, "the referee's run has an id");
    if (config_.resume) resume(config_.resume->checkpoint);
  }

  void start(Time now, Outbox& out) {
    now_ = now;
    started_ = now;
    deadline_ = now + config_.startup_timeout;
    out.publish(ToGameSpec(spec_));
    // A predecessor's last reports may never have reached every reader: it
    // died between the store applying an episode's last step and its report
    // (docs/simulator-defects.md, FOUND-4), or with a report published but
    // not yet repaired to a reader that lost it (FOUND-5). The finished
    // episodes' reports are sent again, as many as the topic's durable
    // history keeps, so the new writer's history is what the old one's was
    // (an identical report is the same one to its readers).
    if (config_.resume) {
      const std::size_t keep = kEpisodeReportHistory;
      const std::size_t first = episodes_.size() > keep ? episodes_.size() - keep : 0;
      for (std::size_t e = first; e < episodes_.size(); ++e) out.publish(ReportOf(e, episodes_[e]));
    }
    if (!pending_.empty()) {
      pending_.front().started = now;
      step_started_ = now;
      sent_ = now;
      out.publish(pending_.front().tick);
      out.publish(pending_.front().transition);
    }
    advance(now, out);
  }

  void on_input(Time now, const Input& input, Outbox& out) {
    now_ = now;
    if (phase_ == Phase::kDone) return;
    if (const auto* matched = std::get_if<WritersMatched>(&input)) {
      if (matched->topic == Topic::kAction) agent_writers_ = matched->writers;
    } else if (const auto* delivery = std::get_if<Delivery>(&input)) {
      take(now, *delivery);
    }
    advance(now, out);
  }

  void on_timer(Time now, Outbox& out) {
    now_ = now;
    if (phase_ == Phase::kDone) return;
    advance(now, out);
    if (phase_ == Phase::kCollecting || phase_ == Phase::kAwaitingTable) stalled(now, out);
    if (phase_ == Phase::kStarting && !pending_.empty() && now - sent_ >= config_.retick) {
      re_announce_pending(now, out);
      sent_ = now;
    }
    if ((phase_ == Phase::kStarting || phase_ == Phase::kFinalTable) && now > deadline_) {
      throw RuntimeFailure("timed out after " + SecondsText(config_.startup_timeout) + " s waiting for " +
                           waiting_for());
    }
  }

  Time next_timer() const {
    switch (phase_) {
      case Phase::kStarting: {
        // A resumed pending step is announced again while its table is awaited.
        const Time again = !pending_.empty() ? sent_ + config_.retick : kNever;
        if (config_.wait_walkers == 0 && now_ < started_ + config_.start_grace) {
          return std::min(again, started_ + config_.start_grace);
        }
        return std::min(again, deadline_ + std::chrono::milliseconds(1));
      }
      case Phase::kFinalTable: return deadline_ + std::chrono::milliseconds(1);
      case Phase::kCollecting:
      case Phase::kAwaitingTable: return sent_ + config_.retick;
      case Phase::kFinalStats: return deadline_;
      case Phase::kDone: return kNever;
    }
    return kNever;
  }

  bool finished() const { return phase_ == Phase::kDone; }
  const RunSpec& spec() const { return spec_; }
  const ProbabilityTable& table() const { return replica_.table(); }
  // The whole table at a version past `step` (its updates applied).
  bool table_past(std::uint64_t step) const { return replica_.complete() && replica_.min_version() > step; }

 private:
  void resume(const proto::StoreCheckpoint& c) {
    const int n = spec_.game->num_agents();
    driver_.restore(PositionOf(c, n));
    for (const proto::EpisodeRecord& r : c.episodes()) episodes_.push_back(FromRecord(r, n));
    std::optional<std::vector<std::uint8_t>> replayed;
    if (config_.track_nash && spec_.mode == RunMode::kLockstep) replayed = ReplayNashJudgement(spec_, episodes_);
    // Without a replay the finished episodes count as off the Nash path: judged from the resumed step on.
    nash_ = replayed ? *replayed : std::vector<std::uint8_t>(episodes_.size(), 0);
    figures_.resumed_episodes_replayed = replayed.has_value();
    figures_.resumed_at_step = static_cast<std::int64_t>(driver_.step());
    resumed_line_ = "resuming run " + std::to_string(spec_.run_id) + " at step " + std::to_string(driver_.step()) +
                    " (episode " + std::to_string(driver_.episode()) + ", step " +
                    std::to_string(driver_.episode_step()) + " of it)";
    if (spec_.partitions > 1 && c.has_pending() && c.pending().has_transition()) resume_pending(c.pending());
  }

  // Over several partitions, partition 0's checkpoint may hold a step whose
  // updates it holds and whose Transition was out (checkpoint.proto,
  // PendingStep): the referee goes on as the one that sent it, with that step
  // played and its table awaited, announcing its Tick and Transition again
  // until it is in (a partition may still lack some of the step's updates).
  void resume_pending(const proto::PendingStep& p) {
    const wire::Tick tick = PendingTick(spec_.run_id, p);
    if (tick.step() != driver_.step() || tick.old_state() != driver_.state() ||
        static_cast<int>(tick.episode()) != driver_.episode() ||
        static_cast<int>(tick.episode_step()) != driver_.episode_step()) {
      throw UsageError("the store's checkpoint holds pending step " + std::to_string(tick.step()) +
                       " that is not where its run position stands (step " + std::to_string(driver_.step()) + ")");
    }
    const wire::Transition transition = PendingTransition(spec_.run_id, p);
    driver_.record_step(FromTransition(spec_, transition), StepUpdates(spec_, layout_, tick));
    pending_.push_back(Pending{tick, transition, Time{}, false});
    tick_ = tick;
    resumed_line_ += "; its step " + std::to_string(tick.step()) + " was played, awaiting its table";
  }

  // --- inputs -------------------------------------------------------------

  void take(Time now, const Delivery& delivery) {
    const Payload& p = *delivery.payload;
    if (const auto* shard = std::get_if<wire::AutomatonShard>(&p)) {
      check_not_behind(*shard);
      replica_.apply(*shard);
    } else if (const auto* stats = std::get_if<wire::StoreStats>(&p)) {
      if (stats->run_id() != spec_.run_id) return;
      figures_.stores[stats->partition()] = *stats;
      figures_.store_peak_updates_per_second =
          std::max(figures_.store_peak_updates_per_second, stats->updates_per_second());
    } else if (const auto* a = std::get_if<wire::WalkerAssignment>(&p)) {
      if (a->run_id() == spec_.run_id) walkers_.on_assignment(*a, delivery.writer);
    } else if (const auto* action = std::get_if<wire::AgentAction>(&p)) {
      take_action(now, *action);
    }
    const int walkers = walkers_.count();
    figures_.walkers_max = std::max(figures_.walkers_max, walkers);
    figures_.walkers_distinct = walkers_.took_part();
    if (walkers > 0) {
      ever_walkers_ = true;
      last_walkers_ = now;
    }
  }

  // Lockstep versions only grow within one store; a store that comes back
  // behind the run lost steps the agents and walkers already built on.
  void check_not_behind(const wire::AutomatonShard& shard) const {
    if (spec_.mode != RunMode::kLockstep || shard.run_id() != spec_.run_id || !replica_.complete() ||
        shard.version() >= replica_.min_version()) {
      return;
    }
    throw UsageError("the store came back at step " + std::to_string(shard.version()) + ", behind the run's step " +
                     std::to_string(replica_.min_version()) +
                     " (its checkpoint is older than what it had published): lockstep recovery needs the store to "
                     "checkpoint every step (--checkpoint-every-steps 1)");
  }

  bool answers_announced(const wire::AgentAction& a) const {
    if (phase_ == Phase::kCollecting && a.step() == tick_.step()) return true;
    return std::any_of(pending_.begin(), pending_.end(), [&](const Pending& p) { return a.step() == p.tick.step(); });
  }

  void take_action(Time now, const wire::AgentAction& a) {
    if (a.run_id() != spec_.run_id || !answers_announced(a)) return;
    const auto agent = static_cast<int>(a.agent());
    if (agent >= static_cast<int>(joint_.size())) return;
    heard_[agent] = now;
    if (phase_ != Phase::kCollecting || a.step() != tick_.step()) return;  // an answer to the re-announced pending step
    if (joint_[agent] >= 0 || a.action() >= spec_.game->num_actions(tick_.old_state(), agent)) return;
    joint_[agent] = a.action();
    if (--missing_ == 0) figures_.round_trip_us.push_back(Micros(now - step_started_));
  }

  // --- the run ------------------------------------------------------------

  void advance(Time now, Outbox& out) {
    for (;;) {
      const Phase before = phase_;
      step_phase(now, out);
      if (phase_ == before) return;
    }
  }

  void step_phase(Time now, Outbox& out) {
    switch (phase_) {
      case Phase::kStarting:
        refuse_store_ahead();
        if (!started_playing(now)) return;
        if (!resumed_line_.empty()) out.log(resumed_line_);
        loop_start_ = now;
        // A resumed pending step: its table is in (started_playing).
        if (settle_pending(now) && driver_.episode_over()) end_episode(out);
        next_step(now, out);
        return;
      case Phase::kCollecting:
        refuse_store_ahead();
        if (settle_pending(now) && !table_ready_) table_ready_ = now;
        if (missing_ == 0 && pending_.size() < kMaxPending) complete_step(now, out);
        return;
      case Phase::kAwaitingTable:
        settle_pending(now);
        if (!pending_.empty()) return;
        if (reported_) out.log("step " + std::to_string(tick_.step()) + " applied after " +
                               std::to_string(Secs(now - step_started_)) + " s; going on");
        end_episode(out);
        next_step(now, out);
        return;
      case Phase::kFinalTable:
        if (!replica_.at_version(kFinalVersion)) return;
        end_loop(now);
        return;
      case Phase::kFinalStats:
        if (stores_at(final_version()) || now >= deadline_) finish(now, out);
        return;
      case Phase::kDone:
        return;
    }
  }

  // Lockstep: a store past the step this referee plays (starts at, or collects
  // actions for) applied a step with a Transition a crashed predecessor sent
  // after the checkpoint this one resumed from was read. No agent answers a
  // step whose table is gone, but the store's newer checkpoint holds the
  // position: exit 3 and be restarted to read it (docs/simulator-defects.md, FOUND-3).
  void refuse_store_ahead() const {
    if (spec_.mode != RunMode::kLockstep || !replica_.complete()) return;
    const std::uint64_t version = replica_.min_version();
    if (version <= driver_.step() || version == kFinalVersion) return;
    throw RuntimeFailure("the store is at step " + std::to_string(version) + ", past step " +
                         std::to_string(driver_.step()) + " where this referee starts; restarting to read its newer checkpoint");
  }

  bool started_playing(Time now) const {
    const int n = spec_.game->num_agents();
    return replica_.at_version(driver_.step()) && agent_writers_ >= n && walkers_ready(now);
  }

  // --wait-walkers N: N walkers hold groups; otherwise whoever is there once
  // start_grace has passed.
  bool walkers_ready(Time now) const {
    if (spec_.dummy_groups == 0) return true;
    if (config_.wait_walkers > 0) return walkers_.count() >= std::min(config_.wait_walkers, spec_.dummy_groups);
    return now - started_ >= config_.start_grace;
  }

  std::string waiting_for() const {
    if (phase_ == Phase::kFinalTable) return "the store's final table";
    const int n = spec_.game->num_agents();
    if (!replica_.at_version(driver_.step())) return "the automata store at version " + std::to_string(driver_.step());
    if (agent_writers_ < n) return std::to_string(n) + " agent(s)";
    return std::to_string(std::min(config_.wait_walkers, spec_.dummy_groups)) + " walker(s)";
  }

  bool dummies_may_act(Time now) const {
    if (spec_.dummy_groups == 0) return false;
    if (spec_.mode == RunMode::kLockstep || walkers_.count() > 0) return true;
    return ever_walkers_ && now - last_walkers_ < config_.walker_grace;
  }

  // The next step of the run, or its end.
  void next_step(Time now, Outbox& out) {
    if (driver_.run_over()) {
      if (spec_.mode == RunMode::kAsync) {
        phase_ = Phase::kFinalTable;
        deadline_ = now + config_.startup_timeout;
        return;
      }
      end_loop(now);
      return;
    }
    tick_ = wire::Tick();
    tick_.run_id(spec_.run_id);
    tick_.episode(static_cast<std::uint32_t>(driver_.episode()));
    tick_.episode_step(static_cast<std::uint32_t>(driver_.episode_step()));
    tick_.step(driver_.step());
    tick_.old_state(driver_.state());
    tick_.dummies_act(dummies_may_act(now));
    std::fill(joint_.begin(), joint_.end(), -1);
    missing_ = spec_.game->num_agents();
    step_started_ = now;
    sent_ = now;
    table_ready_ = pending_.size() < kMaxPending ? std::optional<Time>(now) : std::optional<Time>();
    first_retick_.reset();
    reported_ = false;
    phase_ = Phase::kCollecting;
    out.publish(tick_);
  }

  // Every action is in: the transition goes out and the driver advances.
  void complete_step(Time now, Outbox& out) {
    if (reported_) {
      out.log("step " + std::to_string(tick_.step()) + ": every agent answered after " +
              std::to_string(Secs(now - step_started_)) + " s; going on");
    }
    const ActorMove move = RealTransition(spec_, tick_.step(), tick_.old_state(), joint_);
    const wire::Transition transition = ToTransition(spec_, tick_.episode(), tick_.step(), move);
    out.publish(transition);
    figures_.entropy_only_steps += spec_.dummy_groups > 0 && !tick_.dummies_act() ? 1 : 0;
    driver_.record_step(move, StepUpdates(spec_, layout_, tick_));
    if (spec_.mode == RunMode::kAsync) {
      if (driver_.episode_over()) end_episode(out);
      next_step(now, out);
      return;
    }
    pending_.push_back(Pending{tick_, transition, now, false});
    if (!driver_.episode_over()) return next_step(now, out);
    // The episode is judged on its last step's table.
    step_started_ = now;
    sent_ = now;
    first_retick_.reset();
    reported_ = false;
    phase_ = Phase::kAwaitingTable;
  }

  // The pending steps whose table is out are settled, oldest first: true when any was.
  bool settle_pending(Time now) {
    bool settled = false;
    while (!pending_.empty() && self_.step_applied(pending_.front().tick.step())) {
      figures_.step_us.push_back(Micros(now - pending_.front().started));
      pending_.pop_front();
      settled = true;
    }
    return settled;
  }

  void end_episode(Outbox& out) {
    EpisodeMetrics metrics = driver_.finish_episode(replica_.table());
    if (config_.track_nash) nash_.push_back(FollowsNashPath(*spec_.game, GreedyPolicy(*spec_.game, replica_.table())));
    out.publish(ReportOf(episodes_.size(), metrics));
    episodes_.push_back(metrics);
  }

  wire::EpisodeReport ReportOf(std::size_t episode, const EpisodeMetrics& metrics) const {
    wire::EpisodeReport report;
    report.run_id(spec_.run_id);
    report.episode(static_cast<std::uint32_t>(episode));
    report.steps(static_cast<std::uint32_t>(metrics.steps));
    for (int i = 0; i < spec_.game->num_agents(); ++i) report.rewards().push_back(metrics.reward[i]);
    report.collisions(static_cast<std::uint32_t>(metrics.collisions));
    report.start_entropy(metrics.start_entropy);
    report.general_entropy(metrics.general_entropy);
    report.la_updates(metrics.la_updates);
    return report;
  }

  std::uint64_t final_version() const { return spec_.mode == RunMode::kLockstep ? driver_.step() : kFinalVersion; }
  // Every store partition's last StoreStats is of `version`.
  bool stores_at(std::uint64_t version) const {
    if (figures_.stores.size() != static_cast<std::size_t>(spec_.partitions)) return false;
    for (const auto& [partition, stats] : figures_.stores) {
      if (stats.version() != version) return false;
    }
    return true;
  }

  void end_loop(Time now) {
    figures_.loop_seconds = Secs(now - loop_start_);
    phase_ = Phase::kFinalStats;
    deadline_ = now + std::chrono::seconds(2);  // the store's last counters, best effort
  }

  void finish(Time now, Outbox& out) {
    figures_.steps = driver_.step();
    figures_.wait_walkers = config_.wait_walkers;
    figures_.run_name = config_.run_name;
    RunFinished finished;
    finished.episodes = episodes_;
    finished.nash = nash_;
    finished.table_sha256 = replica_.table().sha256();
    finished.figures_json = NetFiguresJson(spec_, figures_);
    finished.wall_seconds = Secs(now - started_);
    out.effects.emplace_back(std::move(finished));
    phase_ = Phase::kDone;
  }

  // --- a stalled step -------------------------------------------------------

  // Every `retick`: re-announce the step (and the pending one: a restarted
  // store needs its Tick and Transition; live agents answer the Tick, which
  // shows who is missing), report silent agents, give up after agent_give_up.
  void stalled(Time now, Outbox& out) {
    if (now - sent_ < config_.retick) return;
    if (phase_ == Phase::kCollecting && table_ready_) {
      report_missing(now, *table_ready_, [&](int i) { return joint_[i] < 0; }, "no action", out);
    } else if (first_retick_) {
      const Time since = *first_retick_;
      report_missing(now, step_started_, [&](int i) { return heard_[i] < since; },
                     "no answer to the re-announced step", out);
    }
    if (!first_retick_) first_retick_ = now;
    if (!pending_.empty()) re_announce_pending(now, out);
    if (phase_ == Phase::kCollecting) out.publish(tick_);
    sent_ = now;
  }

  void re_announce_pending(Time now, Outbox& out) {
    Pending& oldest = pending_.front();
    if (!oldest.reported && now - oldest.started >= kStallNotice) {
      oldest.reported = true;
      out.log("step " + std::to_string(oldest.tick.step()) + ": waiting for the store's table at version " +
              std::to_string(oldest.tick.step() + 1) + " (replica " + replica_.describe() + ", " +
              std::to_string(walkers_.count()) + " walker(s) assigned)");
    }
    for (const Pending& p : pending_) {
      out.publish(p.tick);
      out.publish(p.transition);
    }
  }

  // After agent_timeout names the agents `missing` selects (once per step);
  // after agent_give_up the run fails.
  template <class Missing>
  void report_missing(Time now, Time since, Missing missing, const char* what, Outbox& out) {
    const Time waited = now - since;
    if (waited < config_.agent_timeout) return;
    std::string names;
    for (int i = 0; i < static_cast<int>(joint_.size()); ++i) {
      if (missing(i)) names += (names.empty() ? "agent " : ", agent ") + std::to_string(i);
    }
    if (names.empty()) return;
    const std::string step =
        std::to_string(!pending_.empty() && phase_ == Phase::kAwaitingTable ? pending_.back().tick.step() : tick_.step());
    if (waited >= config_.agent_give_up) {
      throw RuntimeFailure("step " + step + ": no action from " + names + " for " + SecondsText(waited) +
                           " s; giving up");
    }
    if (reported_) return;
    reported_ = true;
    ++figures_.agent_waits;
    out.log("step " + step + ": waiting for " + names + " (" + what + " for " + SecondsText(config_.agent_timeout) +
            " s; giving up after " + SecondsText(config_.agent_give_up) + " s)");
  }

  struct Pending {
    wire::Tick tick;
    wire::Transition transition;
    Time started{};
    bool reported = false;
  };

  RefereeMachine& self_;
  RefereeConfig config_;
  RunSpec spec_;
  CounterRng rng_;
  EpisodeDriver driver_;
  TableReplica replica_;
  DummyLayout layout_;
  WalkerPresence walkers_;
  Phase phase_ = Phase::kStarting;
  int agent_writers_ = 0;
  bool ever_walkers_ = false;
  Time last_walkers_{};
  wire::Tick tick_;
  // Lockstep: the steps whose transition is out, their table not yet seen,
  // oldest first. Agents answer Tick(t + 1) from version t (agent_machine.cpp),
  // so step t + 1 may be played before step t is applied, never further ahead.
  static constexpr std::size_t kMaxPending = 2;
  std::deque<Pending> pending_;
  std::vector<int> joint_;
  std::vector<Time> heard_;         // per agent: its last answer to an announced step
  int missing_ = 0;
  Time now_{};
  Time started_{};
  Time loop_start_{};
  Time deadline_{};
  Time step_started_{};
  Time sent_{};
  std::optional<Time> table_ready_;  // since when the agents could answer
  std::optional<Time> first_retick_;
  bool reported_ = false;
  std::string resumed_line_;
  std::vector<EpisodeMetrics> episodes_;
  std::vector<std::uint8_t> nash_;
  NetFigures figures_;
};

RefereeMachine::RefereeMachine(RefereeConfig config) : impl_(std::make_unique<Impl>(*this, std::move(config))) {}
RefereeMachine::~RefereeMachine() = default;
namespace {
// Every entry folds the Ticks it publishes into the Transitions before them.
template <class Entry>
void Folded(Outbox& out, Entry entry) {
  const std::size_t from = out.effects.size();
  entry();
  FoldNextTicks(out, from);
}
}  // namespace

void RefereeMachine::start(Time now, Outbox& out) {
  Folded(out, [&] { impl_->start(now, out); });
}
void RefereeMachine::on_input(Time now, const Input& input, Outbox& out) {
  Folded(out, [&] { impl_->on_input(now, input, out); });
}
void RefereeMachine::on_timer(Time now, Outbox& out) {
  Folded(out, [&] { impl_->on_timer(now, out); });
}
Time RefereeMachine::next_timer() const { return impl_->next_timer(); }
bool RefereeMachine::finished() const { return impl_->finished(); }
const RunSpec& RefereeMachine::spec() const { return impl_->spec(); }
const ProbabilityTable& RefereeMachine::table() const { return impl_->table(); }
bool RefereeMachine::step_applied(std::uint64_t step) const { return impl_->table_past(step); }

}  // namespace lamas::protocol
