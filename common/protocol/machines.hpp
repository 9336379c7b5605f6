// File: machines.hpp
// The four networked roles as state machines (role.hpp), and what each is
// configured with. Timings are durations of the node's own clock.
//
//   referee  owns the game and the run: plays the episodes with the same
//            EpisodeDriver as `lamas train` (common/algorithms/episode_driver.hpp)
//   store    the probability table's single writer: applies reinforcement
//            batches, publishes shards, assigns dummy groups to walkers,
//            checkpoints
//   agent    one real agent: answers each Tick with its action and each
//            Transition with its reinforcement
//   walker   computes the dummy groups the store assigns to it
//
// The store, agents and walkers need nothing but the GameSpec on the wire
// (they refuse one of another protocol version or game hash: UsageError).
//
//   RefereeMachine referee(RefereeConfig{.spec = MakeRunSpec(game, config, seed, mode, run_id)});
//   StoreMachine store(StoreConfig{.checkpoint = true});
#pragma once

#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "common/automata/probability_table.hpp"
#include "common/protocol/role.hpp"
#include "common/protocol/run_spec.hpp"
#include "common/protocol/shard_view.hpp"
#include "common/protocol/store_core.hpp"

namespace lamas::protocol {

using std::chrono::milliseconds;

// The store's checkpoint a restarted role continues from, with the finished
// episodes' records read back from its episode log.
struct Resumed {
  proto::StoreCheckpoint checkpoint;  // episodes() filled from the log
};

struct RefereeConfig {
  RunSpec spec;                       // run_id set (never 0)
  std::string run_name;               // its name on the domain (the summary's "run")
  int wait_walkers = 0;               // walkers that must hold groups before step 0 (0: see start_grace)
  Time start_grace = std::chrono::seconds(2);   // wait_walkers 0: step 0 waits this long for walkers
  Time walker_grace = std::chrono::seconds(5);  // async: no walker this long, steps go on entropy-only
  Time retick = milliseconds(500);    // a stalled step is re-announced this often
  Time startup_timeout = std::chrono::seconds(120);  // RuntimeFailure when peers never come
  Time agent_timeout = std::chrono::seconds(2);      // a silent agent is reported
  Time agent_give_up = std::chrono::seconds(120);    // ... and then the run fails (RuntimeFailure)
  bool track_nash = true;             // judge the greedy policy after every episode
  std::optional<Resumed> resume;      // lockstep: continue the store's checkpointed run
};

// The lockstep store's default: a full checkpoint every this many steps,
// a step record for each of the others (common/persistence/step_log.hpp).
inline constexpr std::int64_t kFullCheckpointEverySteps = 256;
// ... or sooner, before the records since the last one would hold more
// probabilities than this (64 MiB of doubles): where a step changes a large
// table (every automaton of the 16x16 grid's 4 MB, with all dummies acting),
// 256 records would be a 1 GB log that a restart reads and replays whole.
inline constexpr std::int64_t kStepLogMaxValues = std::int64_t{1} << 23;

// Async: how many steps of dummy work the table may lack when an agent's
// update goes in (StoreConfig::max_walker_lag; docs/protocol.md, "Async").
inline constexpr int kMaxWalkerLag = 16;
// ... and the longest an agent's update waits for them.
inline constexpr Time kWalkerLagWait = std::chrono::milliseconds(250);
// "250 ms", for the flags' help and the store's log.
inline std::string WalkerLagWaitText(Time wait = kWalkerLagWait) {
  return std::to_string(std::chrono::duration_cast<std::chrono::milliseconds>(wait).count()) +
         " ms";
}
// Async: the sweeps over its dummy groups a walker makes per real step
// (lamas-walker --sweeps-per-step), and so the dummy work the store holds an
// agent's update for (lamas-store --walker-pace); lamas launch's --walker-pace
// sets both.
inline constexpr double kWalkerPace = 1.0;

struct StoreConfig {
  int partition = 0;                  // this store's partition of the table ...
  int partitions = 1;                 // ... of this many (the run's GameSpec must agree)
  std::uint64_t run_id = 0;           // 0: the first run seen
  std::string expect_game_hash;       // "" = any
  Time publish_period = milliseconds(20);  // async shard publication
  Time stats_period = milliseconds(500);
  Time walker_timeout = milliseconds(1000);  // a walker silent this long is dropped
  bool checkpoint = false;            // emit CheckpointWrite effects
  std::int64_t checkpoint_every_steps = -1;  // -1: lockstep 1, async 0
  double checkpoint_every_seconds = -1;      // -1: lockstep 0, async 1
  double checkpoint_sync_seconds = 1.0;      // sync at most this often (0: every one)
  // Lockstep over one partition: a full checkpoint every this many checkpointed
  // steps, a StepRecord for each step between them (1: full every time).
  std::int64_t full_checkpoint_every_steps = kFullCheckpointEverySteps;
  std::int64_t step_log_max_values = kStepLogMaxValues;  // ... or once the log holds this many
  // Async: an agent's batch of step t is applied only once the table holds
  // the live walkers' dummy work of the steps before t + 1 - max_walker_lag
  // (counted in sweeps of every dummy group at walker_pace sweeps per step),
  // or after walker_lag_wait; -1 (or walker_pace 0): never held.
  int max_walker_lag = kMaxWalkerLag;
  double walker_pace = kWalkerPace;
  Time walker_lag_wait = kWalkerLagWait;
  bool verbose = false;               // log every reassignment of the walkers
  std::optional<Resumed> resume;      // the checkpoint found at start, if any
};

struct AgentConfig {
  int agent = 0;
  std::uint64_t run_id = 0;           // 0: the first run seen
  std::string expect_game_hash;
  int max_staleness = 0;              // async: steps the agents' own updates may lag
  Time staleness_wait = milliseconds(250);  // async: the longest wait for that table
  std::uint64_t incarnation = 0;      // fresh per process start (batches are deduplicated by it)
};

struct WalkerConfig {
  std::string id;                     // unique on the domain
  std::uint64_t run_id = 0;           // 0: the first run seen
  std::string expect_game_hash;
  Time heartbeat = milliseconds(200);
  int batch = kWalkerBatchSize;       // async: reinforcements per batch (one datagram)
  double sweeps_per_step = kWalkerPace;  // async: pace cap (0: none)
  std::uint64_t incarnation = 0;      // fresh per process start (batches are deduplicated by it)
  bool verbose = false;               // log every assignment taken
};

// Why the referee of `spec` cannot continue the run of the store's checkpoint
// `checkpoint` ("" when it can): another game, seed or algorithm, or async.
std::string ResumeRefusal(const proto::StoreCheckpoint& checkpoint, const RunSpec& spec);

// The referee: publishes GameSpec, waits for the store's table, the agents and
// (with a grace period) walkers, then plays the episodes: a Tick per step, the
// agents' actions back, the Transition out; lockstep waits for each step's
// table before the next step's actions count. Ends with RunFinished.
class RefereeMachine : public Role {
 public:
  explicit RefereeMachine(RefereeConfig config);
  ~RefereeMachine() override;

  void start(Time now, Outbox& out) override;
  void on_input(Time now, const Input& input, Outbox& out) override;
  void on_timer(Time now, Outbox& out) override;
  Time next_timer() const override;
  bool finished() const override;

  const RunSpec& spec() const;
  // The table as the referee last received it (the final one once finished).
  const ProbabilityTable& table() const;

 protected:
  // Lockstep: every update of `step` is applied (the whole table is in at a
  // version past `step`). A seam for the simulator's planted-defect tests.
  virtual bool step_applied(std::uint64_t step) const;

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

// The automata store: learns the run from GameSpec, then applies batches
// (lockstep: a step's updates once all are in, in LaLearner's order; async: as
// they come, each (source, incarnation, batch) once), publishes shards, assigns
// dummy groups to live walkers, emits CheckpointWrite on its schedule.
class StoreMachine : public Role {
 public:
  explicit StoreMachine(StoreConfig config);
  ~StoreMachine() override;

  void start(Time now, Outbox& out) override;
  void on_input(Time now, const Input& input, Outbox& out) override;
  void on_timer(Time now, Outbox& out) override;
  Time next_timer() const override;
  bool finished() const override;

  // nullptr until the run's GameSpec arrived.
  const RunSpec* spec() const;
  const ProbabilityTable* table() const;
  std::uint64_t updates_applied() const;  // every reinforcement applied to the table
  const StoreCounters& counters() const;
  std::uint64_t updates_rejected() const;
  // Lockstep: dummy updates it computed itself because no walker was live.
  std::uint64_t own_dummy_updates() const;
  std::size_t walkers_live() const;       // walkers the store assigns dummy groups to now

 protected:
  // A batch not applied before (async: by source, incarnation and batch
  // number). Seam for the planted-defect tests.
  virtual bool fresh_batch(const wire::ReinforcementBatch& batch);
  // The finished episodes a resumed store continues with (the checkpoint's,
  // read back from the episode log). Seam for the planted-defect tests.
  virtual std::vector<proto::EpisodeRecord> resumed_episodes(const proto::StoreCheckpoint& checkpoint);

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
  std::map<std::pair<std::string, std::uint64_t>, std::uint64_t> last_batch_of_;  // fresh_batch's memory
};

// One real agent.
class AgentMachine : public Role {
 public:
  explicit AgentMachine(AgentConfig config);
  ~AgentMachine() override;

  void start(Time now, Outbox& out) override;
  void on_input(Time now, const Input& input, Outbox& out) override;
  void on_timer(Time now, Outbox& out) override;
  Time next_timer() const override;
  bool finished() const override;

  const RunSpec* spec() const;
  // Action -> transition round trips measured so far (microseconds of its clock).
  const std::vector<double>& round_trips_us() const;

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

// One dummy walker.
class WalkerMachine : public Role {
 public:
  explicit WalkerMachine(WalkerConfig config);
  ~WalkerMachine() override;

  void start(Time now, Outbox& out) override;
  void on_input(Time now, const Input& input, Outbox& out) override;
  void on_timer(Time now, Outbox& out) override;
  Time next_timer() const override;
  bool finished() const override;

  const RunSpec* spec() const;
  std::uint64_t reinforcements_sent() const;
  // Of those, the ones sent to store partitions other than the one it sent
  // the most to (its home): with several partitions, the updates that cross
  // to another host when a walker runs beside its home partition's store.
  std::uint64_t reinforcements_off_home() const;

 protected:
  // Takes the dummy groups of a newer assignment: replaces the groups held.
  // Seam for the planted-defect tests.
  virtual void take_groups(std::vector<int>& held, const std::vector<int>& assigned);

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace lamas::protocol
