// The four role machines in one process, without DDS and without the
// simulator: exact single-step checks of the store's ingest rules, and a whole
// run over an instant, lossless in-process wire that must end with exactly the
// in-process engine's table.
#include "common/protocol/machines.hpp"

#include <google/protobuf/io/coded_stream.h>
#include <google/protobuf/io/zero_copy_stream_impl_lite.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <deque>
#include <map>
#include <memory>

#include "common/experiments/train_runner.hpp"
#include "common/games/registry.hpp"
#include "common/persistence/step_log.hpp"
#include "common/protocol/step_rules.hpp"
#include "common/protocol/table_replica.hpp"
#include "tests/protocol/tick_of.hpp"

namespace lamas::protocol {
namespace {

using std::chrono::milliseconds;

RunConfig Proposed(int episodes) {
  RunConfig config;
  config.episodes = episodes;
  return config;
}

// Every published sample goes at once to every role that reads its topic (the
// writer excluded), in publication order; time stands still unless advanced.
class InstantWire {
 public:
  void add(RoleKind kind, std::unique_ptr<Role> role) {
    nodes_.push_back({kind, std::move(role), next_writer_++});
    Outbox out;
    nodes_.back().role->start(now_, out);
    collect(nodes_.size() - 1, out);
  }

  // Delivers until nothing is in flight; fires due timers when idle.
  void run_until(const std::function<bool()>& done, Time limit) {
    while (!done()) {
      if (!queue_.empty()) {
        deliver_one();
        continue;
      }
      Time next = kNever;
      for (const Node& n : nodes_) next = std::min(next, n.role->next_timer());
      ASSERT_LT(next, limit) << "the run stalled at " << now_.count() << " ns";
      now_ = std::max(now_, next);
      for (std::size_t i = 0; i < nodes_.size(); ++i) {
        if (nodes_[i].role->next_timer() > now_) continue;
        Outbox out;
        nodes_[i].role->on_timer(now_, out);
        collect(i, out);
      }
    }
  }

  void matched(std::size_t node, Topic topic, int writers) {
    Outbox out;
    nodes_[node].role->on_input(now_, WritersMatched{topic, writers}, out);
    collect(node, out);
  }

  std::vector<RunFinished> finished;
  std::vector<CheckpointWrite> checkpoints;  // the store's, in order
  int ticks_alone = 0;                       // Ticks published on their own
  int ticks_folded = 0;                      // Ticks published inside the Transition before them

 private:
  struct Node {
    RoleKind kind;
    std::unique_ptr<Role> role;
    WriterId writer;
  };
  struct InFlight {
    std::size_t from;
    Payload payload;
  };

  void collect(std::size_t from, Outbox& out) {
    for (Effect& e : out.effects) {
      if (auto* p = std::get_if<Payload>(&e)) {
        ticks_alone += std::holds_alternative<wire::Tick>(*p) ? 1 : 0;
        const auto* transition = std::get_if<wire::Transition>(p);
        ticks_folded +=
            transition != nullptr ? static_cast<int>(transition->next_tick().size()) : 0;
        queue_.push_back({from, std::move(*p)});
      }
      if (auto* f = std::get_if<RunFinished>(&e)) finished.push_back(std::move(*f));
      if (auto* w = std::get_if<CheckpointWrite>(&e)) checkpoints.push_back(std::move(*w));
    }
  }

  void deliver_one() {
    InFlight m = std::move(queue_.front());
    queue_.pop_front();
    for (std::size_t i = 0; i < nodes_.size(); ++i) {
      const auto& reads = TopicsReadBy(nodes_[i].kind);
      if (i == m.from || std::find(reads.begin(), reads.end(), TopicOf(m.payload)) == reads.end()) continue;
      Outbox out;
      nodes_[i].role->on_input(now_, Delivery{&m.payload, nodes_[m.from].writer}, out);
      collect(i, out);
    }
  }

  std::vector<Node> nodes_;
  std::deque<InFlight> queue_;
  Time now_{0};
  WriterId next_writer_ = 1;
};

std::string InProcessTableHash(const GamePtr& game, const RunConfig& config, std::uint64_t seed) {
  TrainRequest request;
  request.game = game;
  request.config = config;
  request.seed = seed;
  request.runs = 1;
  request.threads = 1;
  request.track_nash = false;
  return RunTraining(request).runs.at(0).table_sha256;
}

// A lockstep run of `config` (seed 4) over `wire`, to its end: the referee,
// a store configured as `store`, two agents and `walkers` walkers.
void RunLockstep(InstantWire& wire, const GamePtr& game, const RunConfig& config, int walkers,
                 const StoreConfig& store) {
  RefereeConfig referee;
  referee.spec = MakeRunSpec(game, config, /*seed=*/4, RunMode::kLockstep, /*run_id=*/99);
  referee.wait_walkers = walkers;
  referee.track_nash = false;
  wire.add(RoleKind::kReferee, std::make_unique<RefereeMachine>(referee));
  wire.add(RoleKind::kStore, std::make_unique<StoreMachine>(store));
  for (int i = 0; i < 2; ++i) {
    AgentConfig agent;
    agent.agent = i;
    wire.add(RoleKind::kAgent, std::make_unique<AgentMachine>(agent));
  }
  for (int w = 0; w < walkers; ++w) {
    WalkerConfig walker;
    walker.id = "walker-" + std::to_string(w);
    wire.add(RoleKind::kWalker, std::make_unique<WalkerMachine>(walker));
  }
  wire.matched(0, Topic::kAction, 2);
  wire.run_until([&] { return !wire.finished.empty(); }, std::chrono::seconds(600));
}

void ExpectLockstepRunMatchesTrain(int walkers) {
  const GamePtr game = LoadGame("gg1");
  const RunConfig config = Proposed(30);
  InstantWire wire;
  RunLockstep(wire, game, config, walkers, StoreConfig{});
  ASSERT_EQ(wire.finished.size(), 1u);
  EXPECT_EQ(wire.finished[0].episodes.size(), 30u);
  EXPECT_EQ(wire.finished[0].table_sha256, InProcessTableHash(game, config, 4)) << walkers << " walker(s)";
  // Every step but an episode's first announced its Tick inside the step
  // before's Transition (wire version 6), read by the walkers too.
  int steps = 0;
  for (const EpisodeMetrics& e : wire.finished[0].episodes) steps += e.steps;
  EXPECT_EQ(wire.ticks_alone, 30);
  EXPECT_EQ(wire.ticks_folded, steps - 30);
}

// The store's CheckpointWrites of a 30-episode lockstep run with two walkers
// and a full checkpoint every `full_every` steps.
std::vector<CheckpointWrite> LockstepCheckpoints(std::int64_t full_every,
                                                 std::int64_t max_values = kStepLogMaxValues) {
  StoreConfig store;
  store.checkpoint = true;
  store.full_checkpoint_every_steps = full_every;
  store.step_log_max_values = max_values;
  InstantWire wire;
  RunLockstep(wire, LoadGame("gg1"), Proposed(30), /*walkers=*/2, store);
  EXPECT_EQ(wire.finished.size(), 1u);
  return std::move(wire.checkpoints);
}

// Protobuf maps (the counters) serialise in no fixed order unless asked to.
std::string DeterministicBytes(const google::protobuf::Message& m) {
  std::string bytes;
  {
    google::protobuf::io::StringOutputStream stream(&bytes);
    google::protobuf::io::CodedOutputStream coded(&stream);
    coded.SetSerializationDeterministic(true);
    EXPECT_TRUE(m.SerializeToCodedStream(&coded));
  }
  return bytes;
}

// After every write, what a restart would load (the last full checkpoint with
// the step log replayed over it) is byte for byte the checkpoint the store
// writes when it rewrites the whole table every step.
// The checkpoint the store writes at each version when it rewrites the whole
// table every step, and how many writes that makes.
struct EveryStep {
  std::map<std::uint64_t, std::string> checkpoints;
  std::size_t writes = 0;
};
EveryStep EveryStepsFullCheckpoint() {
  EveryStep every_step;
  for (const CheckpointWrite& w : LockstepCheckpoints(1)) {
    EXPECT_FALSE(w.step);
    every_step.checkpoints[w.checkpoint.version()] = DeterministicBytes(w.checkpoint);
    ++every_step.writes;
  }
  EXPECT_GT(every_step.checkpoints.size(), 150u);
  return every_step;
}

struct LogShape {
  int records = 0;
  int fulls = 0;
  std::uint64_t most_values = 0;  // the most probabilities the log held at once
};

// Replays `logged` as a restart after each write would, and checks each
// result against `every_step` byte for byte.
LogShape ExpectEveryRestartLoadsThatStepsFullCheckpoint(const std::vector<CheckpointWrite>& logged,
                                                        const EveryStep& every_step) {
  LogShape shape;
  std::optional<proto::StoreCheckpoint> full;
  std::vector<proto::StepRecord> log;
  std::uint64_t values = 0;
  for (const CheckpointWrite& w : logged) {
    if (w.step) {
      log.push_back(*w.step);
      values += static_cast<std::uint64_t>(w.step->changed_values_size());
      shape.most_values = std::max(shape.most_values, values);
      ++shape.records;
    } else {
      full = w.checkpoint;
      log.clear();
      values = 0;
      ++shape.fulls;
    }
    EXPECT_TRUE(full);
    if (!full) return shape;
    proto::StoreCheckpoint loaded = *full;
    EXPECT_EQ(ReplayStepLog(loaded, log), static_cast<int>(log.size()));
    EXPECT_EQ(loaded.version(), w.latest().version());
    const auto expected = every_step.checkpoints.find(loaded.version());
    EXPECT_NE(expected, every_step.checkpoints.end()) << "version " << loaded.version();
    if (expected == every_step.checkpoints.end()) return shape;
    EXPECT_TRUE(DeterministicBytes(loaded) == expected->second) << "version " << loaded.version();
  }
  EXPECT_EQ(logged.size(), every_step.writes);
  return shape;
}

// After every write, what a restart would load (the last full checkpoint with
// the step log replayed over it) is byte for byte the checkpoint the store
// writes when it rewrites the whole table every step.
TEST(StepLog, ReplayedOverTheLastFullCheckpointGivesEveryStepsFullCheckpoint) {
  const EveryStep every_step = EveryStepsFullCheckpoint();
  const LogShape shape =
      ExpectEveryRestartLoadsThatStepsFullCheckpoint(LockstepCheckpoints(7), every_step);
  // One full checkpoint in seven steps (and the first and the last).
  EXPECT_GT(shape.records, 5 * shape.fulls);
  EXPECT_GE(shape.fulls, static_cast<int>(every_step.checkpoints.size() / 7));
}

// Where a step changes a large part of the table the log is bounded by what
// it holds, not only by its step count: a full checkpoint comes before the
// records since the last one would hold more probabilities than the bound
// (GG1 here, with a bound of about four steps' records; the default 256 steps
// would give none between the first and the last).
TEST(StepLog, AFullCheckpointComesBeforeTheLogWouldHoldMoreValuesThanItsBound) {
  const EveryStep every_step = EveryStepsFullCheckpoint();
  constexpr std::int64_t kBound = 1500;
  const LogShape shape = ExpectEveryRestartLoadsThatStepsFullCheckpoint(
      LockstepCheckpoints(kFullCheckpointEverySteps, kBound), every_step);
  EXPECT_LE(shape.most_values, static_cast<std::uint64_t>(kBound));
  EXPECT_GT(shape.most_values,
            static_cast<std::uint64_t>(kBound) / 2);  // it was not full every step
  EXPECT_GE(shape.fulls, static_cast<int>(every_step.checkpoints.size() / 8));
  EXPECT_GT(shape.records, 2 * shape.fulls);
}

// The referee announces a stalled step again every 500 ms; an agent that has
// the step but not the store's table still says so after two seconds.
TEST(RoleMachines, AnAgentWithoutTheTableSaysSoWhileTheStepIsAnnouncedAgain) {
  const RunSpec spec = MakeRunSpec(LoadGame("gg1"), Proposed(5), /*seed=*/1, RunMode::kLockstep, /*run_id=*/7);
  AgentMachine agent(AgentConfig{});
  const Payload game_spec(ToGameSpec(spec));
  const Payload announced(TickOf(spec, 0, spec.game->start_state(), /*dummies_act=*/false));
  Outbox out;
  agent.on_input(Time(0), Delivery{&game_spec, 1}, out);
  std::vector<std::string> lines;
  for (Time now(0); now <= std::chrono::seconds(3); now += milliseconds(500)) {
    agent.on_input(now, Delivery{&announced, 1}, out);
    if (agent.next_timer() <= now) agent.on_timer(now, out);
    for (const Effect& e : out.effects) {
      if (const auto* line = std::get_if<LogLine>(&e)) lines.push_back(line->text);
    }
    out.effects.clear();
  }
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(lines[0].rfind("step 0: waiting for the store's table", 0), 0u) << lines[0];
}

TEST(RoleMachines, LockstepRunOverAnInstantWireWithTwoWalkersEndsWithTheInProcessTable) {
  ExpectLockstepRunMatchesTrain(2);
}

TEST(RoleMachines, LockstepRunWithThreeWalkersEndsWithTheSameTable) { ExpectLockstepRunMatchesTrain(3); }

// The store computes every dummy group while no walker is live (issue 10, item 4).
TEST(RoleMachines, LockstepRunWithNoWalkerEndsWithTheSameTable) { ExpectLockstepRunMatchesTrain(0); }

// Lockstep: Tick(t + 1) comes with Transition(t); the agent answers it from
// version t and its reinforcement of step t, before the store publishes
// version t + 1, with the action version t + 1 gives.
void ExpectTheAgentAnswersTheNextTickFromVersionT(bool folded) {
  const RunSpec spec = MakeRunSpec(LoadGame("gg1"), Proposed(5), /*seed=*/2, RunMode::kLockstep, /*run_id=*/7);
  const MarkovGame& game = *spec.game;
  AgentMachine agent(AgentConfig{});
  std::vector<Effect> effects;
  const auto feed = [&](const Payload& p) {
    Outbox out;
    agent.on_input(Time(0), Delivery{&p, 1}, out);
    for (Effect& e : out.effects) effects.push_back(std::move(e));
  };
  const auto actions = [&] {
    std::vector<wire::AgentAction> found;
    for (const Effect& e : effects) {
      const auto* p = std::get_if<Payload>(&e);
      if (p != nullptr && std::holds_alternative<wire::AgentAction>(*p)) found.push_back(std::get<wire::AgentAction>(*p));
    }
    return found;
  };
  ProbabilityTable table(game);
  feed(Payload(ToGameSpec(spec)));
  for (std::uint32_t s = 0; s < NumShards(spec); ++s) feed(Payload(MakeShard(spec, table, s, 0, 0)));
  const wire::Tick tick = TickOf(spec, 0, game.start_state());
  feed(Payload(tick));
  ASSERT_EQ(actions().size(), 1u);

  // Step 0 as the referee plays it and as the store would apply it.
  std::vector<int> joint;
  for (int i = 0; i < game.num_agents(); ++i) joint.push_back(RealAction(spec, table, 0, tick.old_state(), i));
  const ActorMove move = RealTransition(spec, 0, tick.old_state(), joint);
  ASSERT_FALSE(game.is_terminal(move.outcome.next));
  DummyLayout layout(spec);
  std::vector<PendingUpdate> updates;
  for (int i = 0; i < game.num_agents(); ++i)
    updates.push_back(RealUpdate(spec, table, spec.params(), move, i));
  DummyUpdates(spec, table, layout, spec.params(), 0, layout.acting(tick.old_state(), true),
               updates);
  ProbabilityTable next_table = table;
  ApplyUpdates(updates, spec.params().scheme, next_table);

  wire::Tick next = tick;
  next.step(1);
  next.episode_step(1);
  next.old_state(move.outcome.next);
  wire::Transition transition = ToTransition(spec, 0, 0, move);
  if (folded) {
    transition.next_tick().push_back(next);
    feed(Payload(transition));
  } else {
    feed(Payload(transition));
    feed(Payload(next));
  }
  const std::vector<wire::AgentAction> answered = actions();
  ASSERT_EQ(answered.size(), 2u) << "no answer to Tick(1) on version 0";
  EXPECT_EQ(answered[1].step(), 1u);
  EXPECT_EQ(static_cast<int>(answered[1].action()), RealAction(spec, next_table, 1, next.old_state(), 0));
}

TEST(RoleMachines, ALockstepAgentAnswersTheNextTickBeforeTheStorePublishesItsTable) {
  ExpectTheAgentAnswersTheNextTickFromVersionT(/*folded=*/false);
}

// The same Tick inside Transition(0) is taken as that Transition and then it.
TEST(RoleMachines, ALockstepAgentAnswersATickInsideTheTransitionAsOneSentAfterIt) {
  ExpectTheAgentAnswersTheNextTickFromVersionT(/*folded=*/true);
}

// An async walker plays its groups in the order of their states, whatever the
// order its assignment lists them in (the store's is the seed's placement), so
// that it reads the table, and the store applies its batch, front to back: on
// the 16x16 grid the placement order cost a miss to memory per automaton.
TEST(RoleMachines, AnAsyncWalkerPlaysItsGroupsInTheOrderOfTheirStates) {
  const RunSpec spec =
      MakeRunSpec(LoadGame("gg1"), Proposed(50), /*seed=*/3, RunMode::kAsync, /*run_id=*/9);
  WalkerConfig config;
  config.id = "walker-0";
  WalkerMachine walker(config);
  std::vector<wire::ReinforcementBatch> batches;
  const auto collect = [&](Outbox& out) {
    for (Effect& e : out.effects) {
      if (auto* sent = std::get_if<Payload>(&e);
          sent != nullptr && std::holds_alternative<wire::ReinforcementBatch>(*sent)) {
        batches.push_back(std::get<wire::ReinforcementBatch>(*sent));
      }
    }
  };
  const auto feed = [&](const Payload& p) {
    Outbox out;
    walker.on_input(Time(0), Delivery{&p, 1}, out);
    collect(out);
  };
  const ProbabilityTable table(*spec.game);
  feed(Payload(ToGameSpec(spec)));
  for (std::uint32_t s = 0; s < NumShards(spec); ++s) feed(Payload(MakeShard(spec, table, s, 0, 0)));
  feed(Payload(TickOf(spec, 0, spec.game->start_state())));
  DummyLayout layout(spec);
  std::vector<StateId> states;
  for (int g = 0; g < layout.num_groups(); ++g) states.push_back(layout.position(g));
  std::sort(states.rbegin(), states.rend());  // the order the walker must not keep
  wire::WalkerAssignment assignment;
  assignment.walker(config.id);
  assignment.run_id(spec.run_id);
  assignment.epoch(1);
  assignment.dummy_states(std::vector<std::int32_t>(states.begin(), states.end()));
  feed(Payload(assignment));
  Outbox out;
  walker.on_timer(Time(std::chrono::seconds(1)), out);
  collect(out);
  ASSERT_EQ(batches.size(), 1u);
  std::vector<std::uint32_t> automata;
  for (const wire::Reinforcement& r : batches[0].reinforcements()) automata.push_back(r.automaton());
  // Every group but the one on the real agents' state, two agents each.
  ASSERT_EQ(automata.size(), 2u * (states.size() - 1));
  EXPECT_TRUE(std::is_sorted(automata.begin(), automata.end()));
}

// An async agent of GG1 fed by hand: the store's fresh table published once
// (agent_steps 0), then Ticks and Transitions as the referee sends them, with
// the agent's own updates applied to `own` the way its replica must.
class AsyncAgentByHand {
 public:
  explicit AsyncAgentByHand(int max_staleness)
      : spec_(
            MakeRunSpec(LoadGame("gg1"), Proposed(50), /*seed=*/3, RunMode::kAsync, /*run_id=*/9)),
        agent_(Config(max_staleness)),
        published_(*spec_.game),
        own_(published_),
        state_(spec_.game->start_state()) {
    feed(Payload(ToGameSpec(spec_)));
    for (std::uint32_t s = 0; s < NumShards(spec_); ++s)
      feed(Payload(MakeShard(spec_, published_, s, 0, 0)));
    feed(Payload(TickOf(spec_, 0, state_)));
  }

  // The referee's step `step` (answered) played out: its Transition after
  // Tick(step + 1), which the agent must not answer before its reinforcement.
  // Returns whether Tick(step + 1) was answered.
  bool play(std::uint64_t step) {
    const int joint[2] = {static_cast<int>(answered_.back().action()),
                          RealAction(spec_, published_, step, state_, 1)};
    const ActorMove move = RealTransition(spec_, step, state_, joint);
    const PendingUpdate update = RealUpdate(spec_, own_, spec_.params(), move, 0);
    own_.update(update.automaton, update.action, update.beta, spec_.params().scheme);
    state_ = spec_.game->is_terminal(move.outcome.next) ? EpisodeStart(spec_, step + 1)
                                                        : move.outcome.next;
    const std::size_t before = answered_.size();
    feed(Payload(TickOf(spec_, step + 1, state_)));
    EXPECT_EQ(answered_.size(), before)
        << "Tick(" << step + 1 << ") answered before step " << step << " was reinforced";
    feed(Payload(ToTransition(spec_, 0, step, move)));
    return answered_.size() > before;
  }
  void publish_agent_steps(std::uint64_t agent_steps) {
    for (std::uint32_t s = 0; s < NumShards(spec_); ++s) {
      feed(Payload(MakeShard(spec_, published_, s, 1 + agent_steps, agent_steps)));
    }
  }

  const std::vector<wire::AgentAction>& answered() const { return answered_; }
  int expected(std::uint64_t step) const { return RealAction(spec_, own_, step, state_, 0); }
  int without_own(std::uint64_t step) const {
    return RealAction(spec_, published_, step, state_, 0);
  }

 private:
  static AgentConfig Config(int max_staleness) {
    AgentConfig config;
    config.max_staleness = max_staleness;
    return config;
  }
  void feed(const Payload& p) {
    Outbox out;
    agent_.on_input(Time(0), Delivery{&p, 1}, out);
    for (Effect& e : out.effects) {
      if (const auto* sent = std::get_if<Payload>(&e);
          sent != nullptr && std::holds_alternative<wire::AgentAction>(*sent)) {
        answered_.push_back(std::get<wire::AgentAction>(*sent));
      }
    }
  }

  RunSpec spec_;
  AgentMachine agent_;
  const ProbabilityTable published_;  // the store's only table: it never applies anything here
  ProbabilityTable own_;              // with the agent's own updates
  StateId state_;
  std::vector<wire::AgentAction> answered_;
};

// Async: the agent's replica holds its own updates from the moment it makes
// them, so while the store's table may lag (--max-staleness 400 here) it
// answers Tick(t + 1) once it has reinforced step t, without any shard: 400
// steps on the fresh table's one publication, every answer the action of the
// table with all the agent's own updates applied, and in some steps not the
// action of the table without them.
TEST(RoleMachines, AnAsyncAgentActsOnItsOwnUpdatesWithoutWaitingForTheStoresTable) {
  AsyncAgentByHand run(/*max_staleness=*/400);
  int changed_by_own = 0;
  for (std::uint64_t step = 0; step < 400; ++step) {
    ASSERT_EQ(run.answered().size(), step + 1)
        << "Tick(" << step << ") not answered without the store";
    ASSERT_EQ(run.answered().back().step(), step);
    ASSERT_EQ(static_cast<int>(run.answered().back().action()), run.expected(step))
        << "step " << step;
    if (run.expected(step) != run.without_own(step)) ++changed_by_own;
    run.play(step);
  }
  EXPECT_GT(changed_by_own, 0) << "no step where the agent's own updates change its action";
}

// --max-staleness S bounds how far the store's table may lag: Tick(t) waits
// for shards whose agent_steps is at least t - S (the walkers' work queues at
// the store with the agents' updates), and is answered once they come.
TEST(RoleMachines, AnAsyncAgentWaitsWhileTheStoresTableLagsMoreThanMaxStalenessSteps) {
  AsyncAgentByHand run(/*max_staleness=*/3);
  for (std::uint64_t step = 0; step < 3; ++step)
    ASSERT_TRUE(run.play(step)) << "Tick(" << step + 1 << ") held";
  EXPECT_FALSE(run.play(3)) << "Tick(4) answered on a table with agent_steps 0 (needs 1)";
  run.publish_agent_steps(1);
  ASSERT_EQ(run.answered().size(), 5u) << "Tick(4) not answered once agent_steps reached 1";
  EXPECT_EQ(static_cast<int>(run.answered().back().action()), run.expected(4));
}

// --- the store, one input at a time ------------------------------------------

class AsyncStore : public ::testing::Test {
 protected:
  explicit AsyncStore(StoreConfig config = {})
      : spec_(MakeRunSpec(LoadGame("gg1"), Proposed(10), 1, RunMode::kAsync, /*run_id=*/5)),
        store_(std::move(config)) {
    const Payload game_spec = ToGameSpec(spec_);
    feed(game_spec);
    shards_ = 0;  // the fresh table's publication at the start
  }

  void feed(const Payload& p) {
    Outbox out;
    store_.on_input(now_, Delivery{&p, 1}, out);
    keep(out);
  }
  // Runs the store's timers up to `ms` later (publication is due every 20 ms).
  void advance(int ms) {
    now_ += milliseconds(ms);
    Outbox out;
    store_.on_timer(now_, out);
    keep(out);
  }
  // The host's measure of what writing the last shards took.
  void write_cost(int ms) {
    Outbox out;
    store_.on_input(now_, WriteCost{Topic::kShard, milliseconds(ms)}, out);
    EXPECT_TRUE(out.effects.empty());
  }
  void keep(Outbox& out) {
    for (Effect& e : out.effects) {
      if (auto* shard = std::get_if<wire::AutomatonShard>(std::get_if<Payload>(&e))) {
        last_agent_steps_ = shard->agent_steps();
        ++shards_;
      } else if (const auto* line = std::get_if<LogLine>(&e)) {
        logs_.push_back(line->text);
      }
    }
  }

  wire::ReinforcementBatch batch(const std::string& source, wire::SourceRole role, std::uint32_t agent,
                                 std::uint64_t incarnation, std::uint64_t number, std::uint64_t step) const {
    wire::ReinforcementBatch b;
    b.source(source);
    b.role(role);
    b.agent(agent);
    b.incarnation(incarnation);
    b.run_id(spec_.run_id);
    b.game_hash(spec_.game_hash);
    b.step(step);
    b.batch(number);
    wire::Reinforcement r;
    r.automaton(3);
    r.action(0);
    r.beta(0.25);
    b.reinforcements().push_back(r);
    return b;
  }

  RunSpec spec_;
  StoreMachine store_;
  Time now_{0};
  std::uint64_t last_agent_steps_ = ~0ull;
  int shards_ = 0;
  std::vector<std::string> logs_;
};

TEST_F(AsyncStore, AMeasuredWriteCostSpacesThePublicationsByFourTimesIt) {
  feed(batch("walker-a", wire::SOURCE_ROLE_WALKER, 0, 11, 0, 0));
  advance(25);
  ASSERT_EQ(shards_, 1);  // GG1's table is one shard, due every 20 ms (plus 4x a few us to build)
  feed(batch("walker-a", wire::SOURCE_ROLE_WALKER, 0, 11, 1, 0));
  advance(25);
  ASSERT_EQ(shards_, 2) << "without a measured cost the period alone spaces them";
  write_cost(50);  // writing that shard took 50 ms: the next waits 20 + 4 x 50 ms
  feed(batch("walker-a", wire::SOURCE_ROLE_WALKER, 0, 11, 2, 0));
  advance(100);
  EXPECT_EQ(shards_, 2);
  advance(100);
  EXPECT_EQ(shards_, 2);
  advance(25);  // 225 ms after the last publication
  EXPECT_EQ(shards_, 3);
}

// The agents wait for the shard that says their step's updates are in: the
// store publishes it once the spacing allows, on its own timer, not at the next
// period or the next batch (before, async steps at --max-staleness 0 waited
// for one of those: about 300 steps/s on GG1 instead of about 1,000).
TEST_F(AsyncStore, TheAgentsUpdatesOfANewStepGoOutWhenTheSpacingAllowsWithoutAnotherInput) {
  feed(batch("walker-a", wire::SOURCE_ROLE_WALKER, 0, 11, 0, 0));
  advance(25);
  ASSERT_EQ(shards_, 1);
  const Time published = now_;
  write_cost(1);  // the next prompt publication may go 4 ms after the last
  feed(batch("agent-0", wire::SOURCE_ROLE_AGENT, 0, 2, 0, 0));
  feed(batch("agent-1", wire::SOURCE_ROLE_AGENT, 1, 2, 0, 0));
  ASSERT_EQ(shards_, 1) << "published sooner than the spacing allows";
  EXPECT_LE(store_.next_timer(), published + milliseconds(4));
  now_ = store_.next_timer();
  Outbox out;
  store_.on_timer(now_, out);
  keep(out);
  EXPECT_EQ(shards_, 2);
  EXPECT_EQ(last_agent_steps_, 1u);
}

// The walkers' dummy work keeps pace with the agents (StoreConfig::
// max_walker_lag, L = kMaxWalkerLag by default): an agent's update of step t
// goes in once the table holds the walkers' sweeps of the steps before t + 1 - L.
class PacedAsyncStore : public AsyncStore {
 protected:
  static constexpr std::uint64_t kLag = kMaxWalkerLag;
  explicit PacedAsyncStore(StoreConfig config = {}) : AsyncStore(std::move(config)) {
    wire::WalkerHeartbeat beat;
    beat.walker("walker-a");
    beat.run_id(spec_.run_id);
    feed(beat);
  }
  // One sweep of every dummy group but the one on the agents' state.
  void sweep() {
    wire::ReinforcementBatch b =
        batch("walker-a", wire::SOURCE_ROLE_WALKER, 0, 11, walker_batches_++, 0);
    const auto updates = static_cast<std::size_t>((spec_.dummy_groups - 1) * 2);
    b.reinforcements().resize(updates, b.reinforcements().front());
    feed(b);
  }
  void agents_reinforce(std::uint64_t step) {
    feed(batch("agent-0", wire::SOURCE_ROLE_AGENT, 0, 2, step, step));
    feed(batch("agent-1", wire::SOURCE_ROLE_AGENT, 1, 2, step, step));
  }
  std::uint64_t walker_batches_ = 0;
};

TEST_F(PacedAsyncStore, AnAgentsUpdateWaitsForTheWalkersSweepsOfTheStepsBeforeItLessTheLag) {
  ASSERT_GT(spec_.dummy_groups, 1);
  for (std::uint64_t step = 0; step < kLag; ++step) agents_reinforce(step);
  advance(1);
  EXPECT_EQ(store_.counters().walker_waits, 0u)
      << "steps 0 to L - 1 are within the lag of no sweep";
  agents_reinforce(kLag);      // needs sweep 0
  agents_reinforce(kLag + 1);  // needs sweeps 0 and 1
  advance(1);
  EXPECT_EQ(store_.counters().walker_waits, 4u);
  const std::uint64_t before = store_.updates_applied();
  EXPECT_EQ(before, 2 * kLag) << "steps 0 to L - 1 applied, L and L + 1 held";
  sweep();
  const std::uint64_t one_sweep = store_.updates_applied() - before;
  EXPECT_EQ(one_sweep, static_cast<std::uint64_t>((spec_.dummy_groups - 1) * 2) + 2)
      << "the sweep and step L's two updates, not step L + 1's";
  sweep();
  EXPECT_EQ(store_.updates_applied() - before, 2 * one_sweep) << "then step L + 1's";
  advance(25);
  EXPECT_EQ(last_agent_steps_, kLag + 2);
  EXPECT_EQ(store_.counters().walker_wait_timeouts, 0u);
}

TEST_F(PacedAsyncStore, AHeldUpdateGoesInAfterTheWaitWhenTheWalkersDoNotCatchUp) {
  for (std::uint64_t step = 0; step <= kLag; ++step) agents_reinforce(step);
  ASSERT_EQ(store_.counters().walker_waits, 2u);
  const Time held_at = now_;
  EXPECT_LE(store_.next_timer(), held_at + StoreConfig{}.walker_lag_wait)
      << "the store wakes itself for it";
  advance(249);
  EXPECT_EQ(store_.updates_applied(), 2 * kLag);
  advance(1);
  EXPECT_EQ(store_.updates_applied(), 2 * kLag + 2);
  EXPECT_EQ(store_.counters().walker_wait_timeouts, 2u);
}

// A wait that runs out stalls the agents for 250 ms: the store says so at the
// 1st, 10th, 100th, ... and names the flags that fix a pace mismatch.
TEST_F(PacedAsyncStore, AWaitThatRunsOutIsLoggedAtTheFirstAndEveryTenfoldCount) {
  std::uint64_t step = 0;
  for (; step <= kLag; ++step) agents_reinforce(step);
  logs_.clear();
  advance(250);
  ASSERT_EQ(store_.counters().walker_wait_timeouts, 2u);
  ASSERT_EQ(logs_.size(), 1u);
  EXPECT_EQ(
      logs_[0],
      "an agent's update of step " + std::to_string(kLag) + " waited " + WalkerLagWaitText() +
          " for the walkers' dummy work (1 such wait so far): the walkers sweep slower than "
          "--walker-pace 1 per step or are stuck; if they run a lower --sweeps-per-step, give "
          "the store the same --walker-pace");
  for (std::uint64_t beat = 1; beat < 20 && store_.counters().walker_wait_timeouts < 10; ++beat) {
    wire::WalkerHeartbeat alive;  // the walker stays in the roster, only slow
    alive.walker("walker-a");
    alive.run_id(spec_.run_id);
    alive.beat(beat);
    feed(alive);
    agents_reinforce(step++);
    advance(250);
  }
  ASSERT_EQ(store_.counters().walker_wait_timeouts, 10u);
  ASSERT_EQ(logs_.size(), 2u) << "one line for the 1st and one for the 10th, none between";
  EXPECT_NE(logs_[1].find("(10 such waits so far)"), std::string::npos) << logs_[1];
}

// The walkers' pace cap never lets them make up a sweep they missed (a lost
// walker's groups until they are reassigned; a walker that could not keep up
// for the whole wait), so the count starts again from there.
TEST_F(PacedAsyncStore, AfterAWaitRunsOutTheSweepsAreCountedFromThatStep) {
  for (std::uint64_t step = 0; step <= kLag; ++step) agents_reinforce(step);
  advance(250);
  ASSERT_EQ(store_.counters().walker_wait_timeouts, 2u);
  sweep();
  agents_reinforce(kLag + 1);  // one sweep after the step that waited
  EXPECT_EQ(store_.counters().walker_waits, 2u)
      << "held again for the sweeps missed before the wait ran out";
  EXPECT_EQ(store_.updates_applied(),
            2 * (kLag + 2) + static_cast<std::uint64_t>((spec_.dummy_groups - 1) * 2));
}

TEST_F(PacedAsyncStore, AWalkerJoiningStartsTheCountAtTheAgentsStep) {
  for (std::uint64_t step = 0; step < kLag; ++step) agents_reinforce(step);
  wire::WalkerHeartbeat beat;
  beat.walker("walker-b");
  beat.run_id(spec_.run_id);
  feed(beat);  // joins at step L, from where it sweeps
  agents_reinforce(kLag);
  agents_reinforce(kLag + 1);
  EXPECT_EQ(store_.counters().walker_waits, 0u)
      << "held for sweeps of steps before the walker joined";
}

class UnpacedAsyncStore : public PacedAsyncStore {
 protected:
  UnpacedAsyncStore() : PacedAsyncStore(NoLag()) {}
  static StoreConfig NoLag() {
    StoreConfig config;
    config.max_walker_lag = -1;
    return config;
  }
};

TEST_F(UnpacedAsyncStore, AMaxWalkerLagOfMinusOneNeverHoldsAnUpdate) {
  for (std::uint64_t step = 0; step < 4 * kLag; ++step) agents_reinforce(step);
  EXPECT_EQ(store_.updates_applied(), 8 * kLag);
  EXPECT_EQ(store_.counters().walker_waits, 0u);
}

TEST_F(AsyncStore, AWalkerNamedLikeAnAgentDoesNotAdvanceTheAgentsProgress) {
  feed(batch("agent-7", wire::SOURCE_ROLE_WALKER, 7, 1, 0, 40));
  feed(batch("agent-0", wire::SOURCE_ROLE_WALKER, 0, 1, 0, 40));
  feed(batch("agent-1", wire::SOURCE_ROLE_WALKER, 1, 1, 0, 40));
  advance(30);
  EXPECT_EQ(store_.updates_applied(), 3u);
  EXPECT_EQ(last_agent_steps_, 0u) << "walker batches named agent-* counted as the agents' progress";
  feed(batch("agent-0", wire::SOURCE_ROLE_AGENT, 0, 2, 0, 6));
  feed(batch("agent-1", wire::SOURCE_ROLE_AGENT, 1, 2, 0, 8));
  advance(30);
  EXPECT_EQ(last_agent_steps_, 7u) << "the lowest over the agents of (last step + 1)";
}

TEST_F(AsyncStore, ADuplicatedBatchIsAppliedOnceAndCountedAsDuplicates) {
  const Payload b = batch("walker-a", wire::SOURCE_ROLE_WALKER, 0, 11, 0, 0);
  feed(b);
  feed(b);
  EXPECT_EQ(store_.updates_applied(), 1u);
  feed(batch("walker-a", wire::SOURCE_ROLE_WALKER, 0, 11, 1, 0));
  EXPECT_EQ(store_.updates_applied(), 2u);
}

TEST_F(AsyncStore, ARestartedWalkersBatchesAreAppliedFromNumberZeroAgain) {
  feed(batch("walker-a", wire::SOURCE_ROLE_WALKER, 0, 11, 0, 0));
  feed(batch("walker-a", wire::SOURCE_ROLE_WALKER, 0, 11, 1, 0));
  feed(batch("walker-a", wire::SOURCE_ROLE_WALKER, 0, 12, 0, 0));  // the same id, a new process
  EXPECT_EQ(store_.updates_applied(), 3u);
}

// An async store's checkpoint keeps the agents' progress with its table
// (agent_next_steps), and the store restarted from it publishes it again, so
// no agent applies over the restored table the own updates it already holds.
TEST_F(AsyncStore, ARestartedStoreTellsTheAgentsWhichOfTheirUpdatesItsCheckpointHolds) {
  StoreConfig config;
  config.checkpoint = true;
  StoreMachine first(config);
  std::optional<proto::StoreCheckpoint> written;
  const auto run = [&](StoreMachine& store, const Payload* p, Time at) {
    Outbox out;
    if (p != nullptr) {
      store.on_input(at, Delivery{p, 1}, out);
    } else {
      store.on_timer(at, out);
    }
    std::vector<wire::AutomatonShard> shards;
    for (Effect& e : out.effects) {
      if (auto* w = std::get_if<CheckpointWrite>(&e)) written = w->checkpoint;
      if (auto* shard = std::get_if<wire::AutomatonShard>(std::get_if<Payload>(&e))) shards.push_back(*shard);
    }
    return shards;
  };
  const Payload game_spec = ToGameSpec(spec_);
  run(first, &game_spec, Time(0));
  for (std::uint64_t step = 0; step < 5; ++step) {
    const Payload a0 = batch("agent-0", wire::SOURCE_ROLE_AGENT, 0, 1, step, step);
    run(first, &a0, Time(0));
  }
  for (std::uint64_t step = 0; step < 3; ++step) {
    const Payload a1 = batch("agent-1", wire::SOURCE_ROLE_AGENT, 1, 1, step, step);
    run(first, &a1, Time(0));
  }
  run(first, nullptr, Time(0) + std::chrono::milliseconds(1500));  // an async checkpoint is due every second
  ASSERT_TRUE(written.has_value()) << "no checkpoint in 1.5 s";
  ASSERT_EQ(written->agent_next_steps_size(), 2);
  EXPECT_EQ(written->agent_next_steps(0), 5u);
  EXPECT_EQ(written->agent_next_steps(1), 3u);

  config.resume = Resumed{*written};
  StoreMachine second(config);
  std::vector<wire::AutomatonShard> shards = run(second, &game_spec, Time(0));
  for (int ms = 25; shards.empty() && ms <= 100; ms += 25) shards = run(second, nullptr, Time(0) + milliseconds(ms));
  ASSERT_FALSE(shards.empty()) << "the restarted store published nothing in 100 ms";
  EXPECT_EQ(shards.front().agent_next_steps(), (std::vector<std::uint64_t>{5, 3}));
  EXPECT_EQ(shards.front().agent_steps(), 3u);
}

TEST_F(AsyncStore, ABatchOfAnotherRunIsRejectedAndNeverApplied) {
  wire::ReinforcementBatch b = batch("walker-a", wire::SOURCE_ROLE_WALKER, 0, 11, 0, 0);
  b.run_id(spec_.run_id + 1);
  feed(b);
  EXPECT_EQ(store_.updates_applied(), 0u);
  EXPECT_EQ(store_.updates_rejected(), 1u);
}

}  // namespace
}  // namespace lamas::protocol
