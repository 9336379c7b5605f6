#include "common/net/real_agent.hpp"

#include <iostream>
#include <optional>

#include "common/core/error.hpp"
#include "common/net/net_node.hpp"
#include "common/protocol/referee_report.hpp"
#include "common/protocol/stall_notice.hpp"
#include "common/protocol/step_rules.hpp"
#include "common/protocol/table_replica.hpp"

namespace lamas::protocol {}
namespace lamas::net {
using namespace lamas::protocol;  // NOLINT: the roles are built on the protocol core
namespace {

using Clock = std::chrono::steady_clock;

class AgentSession {
 public:
  AgentSession(const AgentOptions& options, NetNode& node, RunSpec spec)
      : options_(options),
        spec_(std::move(spec)),
        ticks_(node.tick),
        transitions_(node.transition),
        shards_(node.shard),
        reports_(node.episode_report),
        actions_(node.action),
        batches_(node.reinforcement),
        replica_(spec_),
        K_(spec_.config.K, spec_.config.K_growth),
        source_("agent-" + std::to_string(options.agent)) {
    for (const dds::ReaderBase* r : std::initializer_list<const dds::ReaderBase*>{
             &ticks_, &transitions_, &shards_, &reports_}) {
      loop_.attach(*r);
    }
  }

  RunEnd run(StopSource& stop) {
    StopScope scope(stop, loop_);
    for (;;) {
      // A tick waiting for fresher shards is looked at again within 5 ms.
      const auto period = tick_ ? std::chrono::milliseconds(5) : std::chrono::milliseconds(200);
      if (loop_.wait(period).stopped) return RunEnd::kStopped;
      for (const wire::AutomatonShard& shard : shards_.take()) replica_.apply(shard);
      for (wire::Tick& tick : ticks_.take()) {
        if (tick.run_id() != spec_.run_id) continue;
        tick_ = std::move(tick);
        tick_seen_ = Clock::now();
      }
      for (wire::Transition& t : transitions_.take()) {
        if (t.run_id() == spec_.run_id) transition_ = std::move(t);
      }
      answer_tick();
      report_wait();
      answer_transition();
      for (const wire::EpisodeReport& report : reports_.take()) {
        if (IsFinalReport(spec_, report)) return finish();
      }
    }
  }

 private:
  // The table this step reads: lockstep needs exactly version `step`.
  bool ready_for(std::uint64_t step) const {
    return spec_.mode == RunMode::kLockstep ? replica_.at_version(step) : replica_.complete();
  }

  // Async: the table holds the agents' updates up to the staleness bound, or
  // the bounded wait for them is over.
  bool fresh_enough(const wire::Tick& tick) const {
    if (spec_.mode != RunMode::kAsync) return true;
    const std::uint64_t need = tick.step() > static_cast<std::uint64_t>(options_.max_staleness)
                                   ? tick.step() - static_cast<std::uint64_t>(options_.max_staleness)
                                   : 0;
    return replica_.agent_steps() >= need ||
           Clock::now() - tick_seen_ >= std::chrono::milliseconds(options_.staleness_wait_ms);
  }

  void answer_tick() {
    if (!tick_ || !ready_for(tick_->step()) || !fresh_enough(*tick_)) return;
    wire::AgentAction out;
    out.agent(static_cast<std::uint32_t>(options_.agent));
    out.run_id(spec_.run_id);
    out.step(tick_->step());
    out.action(static_cast<std::uint8_t>(
        RealAction(spec_, replica_.table(), tick_->step(), tick_->old_state(), options_.agent)));
    actions_.write(out);
    sent_at_ = Clock::now();
    sent_step_ = tick_->step();
    tick_.reset();
  }

  // Once per step after 2 s: why this agent has not answered, so the
  // referee's "waiting for agent k" has its cause in the agent's log.
  void report_wait() {
    if (!tick_ || !stall_.due(tick_->step(), Clock::now())) return;
    std::cerr << "lamas-agent " << options_.agent << ": step " << tick_->step()
              << ": waiting for the store's table (replica " << replica_.describe() << ", "
              << replica_.refused() << " shards refused)" << std::endl;
  }

  void answer_transition() {
    if (!transition_ || !ready_for(transition_->step())) return;
    const ActorMove move = FromTransition(spec_, *transition_);
    if (sent_step_ == transition_->step()) {
      round_trip_us_.push_back(std::chrono::duration<double, std::micro>(Clock::now() - sent_at_).count());
    }
    const double K = K_.at(transition_->episode());
    wire::ReinforcementBatch batch;
    batch.source(source_);
    batch.run_id(spec_.run_id);
    batch.game_hash(spec_.game_hash);
    batch.step(transition_->step());
    batch.batch(batch_++);
    batch.reinforcements().push_back(ToWire(RealUpdate(spec_, replica_.table(), K, move, options_.agent)));
    batches_.write(batch);
    transition_.reset();
  }

  RunEnd finish() {
    Flush(batches_, std::chrono::milliseconds(2000));
    std::cerr << "lamas-agent " << options_.agent << ": " << round_trip_us_.size()
              << " steps, action->transition p50 " << Percentile(round_trip_us_, 0.5) << " us, p99 "
              << Percentile(round_trip_us_, 0.99) << " us\n";
    return RunEnd::kFinished;
  }

  const AgentOptions& options_;
  RunSpec spec_;
  dds::Reader<wire::Tick> ticks_;
  dds::Reader<wire::Transition> transitions_;
  dds::Reader<wire::AutomatonShard> shards_;
  dds::Reader<wire::EpisodeReport> reports_;
  dds::Writer<wire::AgentAction> actions_;
  dds::Writer<wire::ReinforcementBatch> batches_;
  dds::WaitSetLoop loop_;
  TableReplica replica_;
  KSchedule K_;
  std::string source_;
  std::optional<wire::Tick> tick_;
  std::optional<wire::Transition> transition_;
  std::uint64_t batch_ = 0;
  Clock::time_point sent_at_;
  std::uint64_t sent_step_ = ~0ull;
  Clock::time_point tick_seen_;
  StallNotice stall_;
  std::vector<double> round_trip_us_;
};

}  // namespace

void AddAgentFlags(CLI::App& app, AgentOptions& options) {
  AddNodeFlags(app, options.node);
  app.add_option("--agent", options.agent, "which real agent this process plays (0-based)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  app.add_option("--run-id", options.run_id, "join this run only (0: the first run seen)");
  app.add_option("--expect-game-hash", options.expect_game_hash,
                 "refuse a run whose game has another SHA-256");
  app.add_option("--max-staleness", options.max_staleness,
                 "async: steps the agents' own updates may lag behind in the table they act on")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  app.add_option("--staleness-wait-ms", options.staleness_wait_ms,
                 "async: the longest wait for that table before acting anyway")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
}

RealAgent::RealAgent(AgentOptions options, StopSource& stop) : options_(std::move(options)), stop_(stop) {}

RunEnd RealAgent::run() {
  NetNode node(options_.node);
  std::optional<RunSpec> spec = AwaitRunSpec(node, stop_, options_.expect_game_hash, options_.run_id);
  if (!spec) return RunEnd::kStopped;
  if (options_.agent >= spec->game->num_agents()) {
    throw UsageError("--agent " + std::to_string(options_.agent) + ": game '" + spec->game->name() +
                     "' has " + std::to_string(spec->game->num_agents()) + " agents");
  }
  AgentSession session(options_, node, std::move(*spec));
  return session.run(stop_);
}

}  // namespace lamas::net
