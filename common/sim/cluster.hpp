// File: cluster.hpp
// Processes on simulated hosts, run by one single-threaded event loop: each
// node hosts a Role (role.hpp) that a RoleMaker builds afresh for every
// incarnation, reads and writes topics over the simulated Network, and sees
// time only through its own NodeClock. The cluster knows nothing of lamas's
// roles: the topology, the fault plan and the checks (simulation.hpp) drive
// it through boot/crash/at and watch it through ClusterHooks.
//
//   Cluster cluster(seed, LinkModel{}, hooks, trace);
//   const int h = cluster.add_host();
//   const int n = cluster.add_node({.name = "agent-0", .host = h, .reads = ..., .make = ...});
//   cluster.boot(n, Ms(0));
//   cluster.at(Sec(2), [&] { cluster.crash(n); cluster.boot(n, cluster.now() + Ms(300)); });
//   cluster.run(/*limit=*/Sec(600));
#pragma once

#include <cstdint>
#include <deque>
#include <functional>
#include <list>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/protocol/role.hpp"
#include "common/sim/event_queue.hpp"
#include "common/sim/fault_counts.hpp"
#include "common/sim/network.hpp"
#include "common/sim/sim_time.hpp"
#include "common/sim/trace.hpp"

namespace lamas::sim {

using RoleMaker = std::function<std::unique_ptr<protocol::Role>(std::uint32_t incarnation)>;

struct NodeSpec {
  std::string name;
  int host = 0;
  TopicMask reads = 0;
  TopicMask writes = 0;
  int partition = -1;   // a store partition: reads only the batches addressed to it
  NodeClock clock;
  RoleMaker make;
  // Simulated processing time of one role call, from what it handled and
  // what it produced (empty: instant). The node is busy that long: inputs
  // wait, and its publications leave when it is done.
  std::function<Time(const protocol::Delivery* delivery, const protocol::Outbox& out)> cost;
  Time min_timer_gap = Us(20);  // a role that always wants its timer now runs this often
};

enum class RoleError { kRuntimeFailure, kUsageError, kInternal };

class ClusterHooks {
 public:
  virtual ~ClusterHooks() = default;
  // After a role call, before its effects are executed; `delivery` is the
  // input it handled, if it was a delivery.
  virtual void inspect(int /*node*/, const protocol::Delivery* /*delivery*/, const protocol::Outbox& /*out*/) {}
  // Every effect other than a publication, in order.
  virtual void on_effect(int /*node*/, const protocol::Effect& /*effect*/) {}
  virtual void on_booted(int /*node*/) {}
  virtual void on_finished(int /*node*/) {}
  // The role threw (its effects of that call are discarded, the role is
  // still there: the hook decides, e.g. crash and boot it again).
  virtual void on_role_error(int /*node*/, RoleError /*error*/, const std::string& /*what*/) {}
};

class Cluster {
 public:
  Cluster(std::uint64_t seed, LinkModel model, ClusterHooks& hooks, Trace& trace);

  int add_host() { return network_.add_host(); }
  int add_node(NodeSpec spec);
  int num_nodes() const { return static_cast<int>(nodes_.size()); }

  // A new incarnation of `node` starts at `at` (a no-op if it is still up then).
  void boot(int node, Time at);
  // The node's process dies now: its role and everything in flight to it are gone.
  void crash(int node, const std::string& why = "");
  // The node's process dies now and never comes back (a walker that leaves).
  void retire(int node);
  // Runs `action` at true time `at`.
  void at(Time when, std::function<void()> action);
  // Stops the loop after the current event.
  void stop() { stopped_ = true; }

  // Runs events until the queue is empty, stop() or true time `limit`.
  void run(Time limit);

  Time now() const { return now_; }
  // Nothing left to happen (every role waits for an input that cannot come).
  bool idle() const { return queue_.empty(); }
  bool up(int node) const { return nodes_[node].state == State::kUp; }
  bool done(int node) const { return nodes_[node].state == State::kDone; }
  std::uint32_t incarnation(int node) const { return nodes_[node].incarnation; }
  protocol::Role* role(int node) { return nodes_[node].role.get(); }
  const std::string& name(int node) const { return names_[node]; }
  const std::vector<std::string>& names() const { return names_; }
  Network& network() { return network_; }
  FaultCounts& counts() { return counts_; }
  std::uint64_t events() const { return events_; }
  Time local_now(int node) const { return nodes_[node].clock.local(now_); }
  NodeClock& clock(int node) { return nodes_[node].clock; }
  // Simulated processing time the node's roles spent so far (every incarnation).
  Time busy(int node) const { return nodes_[node].busy_total; }

 private:
  enum class State : std::uint8_t { kDown, kUp, kDone, kRetired };
  struct Node {
    NodeSpec spec;
    NodeClock clock;
    std::unique_ptr<protocol::Role> role;
    State state = State::kDown;
    std::uint32_t incarnation = 0;    // current (or last) one
    std::uint32_t incarnations = 0;   // handed out so far
    Time timer_at = kNever;           // true time of the pending timer event
    std::uint64_t timer_gen = 0;
    Time busy_until{0};
    Time busy_total{0};
    // Samples that reached the node while it was busy, in arrival order,
    // and whether a kWake event for them is in the queue. (One wake at a
    // time, not every waiting sample back in the queue at busy_until: a
    // burst of S samples to a busy node cost O(S^2) queue operations.)
    // As in a DDS reader's history, a keep-last-1 topic's instance holds
    // one waiting sample: a newer one replaces it (`last_of`, by topic and
    // instance), so a reader slower than its writer never piles up shards.
    std::list<Event> waiting;
    std::map<std::pair<int, std::uint64_t>, std::list<Event>::iterator> last_of;
    bool wake_pending = false;
    std::vector<int> announced;       // WritersMatched last delivered, by topic (-1: never)
  };

  void dispatch(Event& event);
  void on_start(const Event& event);
  void on_deliver(Event& event);
  void on_timer(const Event& event);
  void on_match(const Event& event);
  void on_liveliness(const Event& event);
  void on_wake(const Event& event);
  void wake_at(int node, Time at);
  // Hands a delivery to the node's role (it is not busy and nothing waits before it).
  void deliver(int node, Event& event);
  // Calls the role, then executes its effects and reschedules its timer.
  template <class Call>
  void call(int node, const protocol::Delivery* delivery, Call&& invoke);
  void input(int node, const protocol::Input& input);
  void announce_writers(int reader);
  void schedule_timer(int node);

  ClusterHooks& hooks_;
  Trace& trace_;
  FaultCounts counts_;
  EventQueue queue_;
  Network network_;
  std::vector<Node> nodes_;
  std::vector<std::string> names_;
  std::vector<std::function<void()>> controls_;
  protocol::Outbox out_;
  Time now_{0};
  bool stopped_ = false;
  std::uint64_t events_ = 0;
};

// Topics whose matched writers a reader is told about (WritersMatched): the
// referee counts the real agents by their action writers.
inline constexpr Topic kAnnouncedTopics[] = {Topic::kAction};

}  // namespace lamas::sim
