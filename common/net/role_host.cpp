#include "common/net/role_host.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <condition_variable>
#include <cstring>
#include <exception>
#include <functional>
#include <iostream>
#include <map>
#include <mutex>
#include <optional>
#include <thread>
#include <tuple>
#include <utility>

#include <fastdds/dds/subscriber/DataReaderListener.hpp>

#include "common/core/error.hpp"
#include "common/dds/waitset_loop.hpp"
#include "common/net/hop_trace.hpp"

namespace lamas::net {
namespace {

using protocol::Delivery;
using protocol::Effect;
using protocol::Outbox;
using protocol::Payload;
using protocol::Role;
using protocol::Time;
using protocol::Topic;
using eprosima::fastdds::dds::InstanceHandle_t;

protocol::WriterId IdOf(const InstanceHandle_t& handle) {
  const eprosima::fastrtps::rtps::octet* bytes = handle.value;
  std::uint64_t a = 0, b = 0;
  std::memcpy(&a, bytes, 8);
  std::memcpy(&b, bytes + 8, 8);
  return a ^ (b * 0x9e3779b97f4a7c15ull);
}

template <class T>
constexpr Topic TopicOfType() {
  return static_cast<Topic>(Payload(std::in_place_type<T>).index());
}

// The most samples taken from one reader per pass: a walker that sends faster
// than the store applies would otherwise keep one take going for ever, and
// nothing else (ticks, heartbeats) would be served.
constexpr std::size_t kSamplesPerPass = 16;

class Channel {
 public:
  virtual ~Channel() = default;
  virtual const dds::ReaderBase& reader() const = 0;
  virtual Topic topic() const = 0;
  // Hands what is available to the role (each sample first to `observe`);
  // true when more may be waiting.
  virtual bool pump(Role& role, Time now, Outbox& out) = 0;
  // Records the channel's samples into `trace` (when it is enabled, also when
  // DDS's receive thread saw them arrive).
  virtual void trace_into(HopTrace& trace) = 0;
  // Installs the reader's listener, once, after trace_into and before the
  // role runs (a listener is never changed under way): DDS's receive thread
  // then calls `serve`, when there is one, after each sample arrives.
  virtual void listen(std::function<void()> serve) = 0;
  std::function<void(const Payload&)> observe;
};

// What DDS's receive thread does when a sample arrives: note the time of the
// first one since the last take (hop traces: the hand-off from that thread to
// the one that takes it), then serve the role when it is served there.
class ArrivalListener : public eprosima::fastdds::dds::DataReaderListener {
 public:
  void on_data_available(eprosima::fastdds::dds::DataReader*) override {
    if (probing) {
      std::int64_t none = 0;
      first_.compare_exchange_strong(none, HopTrace::Now());
    }
    if (serve) serve();
  }
  std::int64_t take() { return first_.exchange(0); }

  // Both set before the listener is installed (ReaderChannel::listen), and kept.
  bool probing = false;
  std::function<void()> serve;

 private:
  std::atomic<std::int64_t> first_{0};
};

template <class T>
class ReaderChannel : public Channel {
 public:
  explicit ReaderChannel(const dds::Topic<T>& topic) : reader_(topic) {}
  ~ReaderChannel() override { reader_.native().set_listener(nullptr); }
  const dds::ReaderBase& reader() const override { return reader_; }
  Topic topic() const override { return TopicOfType<T>(); }

  bool pump(Role& role, Time now, Outbox& out) override {
    const std::int64_t arrived = trace_->enabled() ? listener_.take() : 0;
    auto samples = reader_.take_samples(kSamplesPerPass);
    if (arrived != 0 && !samples.empty() && samples.front().valid) {
      trace_->note(HopTrace::Event::kArrive, Payload(std::in_place_type<T>, samples.front().data), arrived);
    }
    const bool more = samples.size() == kSamplesPerPass;
    for (auto& sample : samples) {
      if (sample.valid) {
        payload_.template emplace<T>(std::move(sample.data));
        if constexpr (requires { sample.data.walker(); }) remember(sample, std::get<T>(payload_).walker().to_string());
        if (observe) observe(payload_);
        trace_->note(HopTrace::Event::kTake, payload_);
        role.on_input(now, Delivery{&payload_, IdOf(sample.publication)}, out);
      } else if (!sample.alive) {
        gone(role, now, sample, out);
      }
    }
    return more;
  }

  void trace_into(HopTrace& trace) override {
    trace_ = &trace;
    listener_.probing = trace.enabled();
  }
  void listen(std::function<void()> serve) override {
    listener_.serve = std::move(serve);
    if (listener_.probing || listener_.serve) {
      reader_.native().set_listener(&listener_,
                                    eprosima::fastdds::dds::StatusMask::data_available());
    }
  }

 private:
  // Keyed by walker (heartbeats): a lost writer or disposed instance is told
  // to the role by the walker's id.
  void remember(const dds::Sample<T>& sample, std::string key) {
    key_of_[IdOf(sample.instance)] = key;
    key_of_[IdOf(sample.publication)] = std::move(key);
  }
  void gone(Role& role, Time now, const dds::Sample<T>& sample, Outbox& out) {
    for (const InstanceHandle_t* handle : {&sample.instance, &sample.publication}) {
      const auto it = key_of_.find(IdOf(*handle));
      if (it == key_of_.end()) continue;
      role.on_input(now, protocol::InstanceGone{TopicOfType<T>(), it->second}, out);
      return;
    }
  }

  dds::Reader<T> reader_;
  ArrivalListener listener_;
  HopTrace* trace_ = nullptr;
  Payload payload_;
  std::map<protocol::WriterId, std::string> key_of_;
};

// `partition`: the store partition whose reinforcement topic is meant.
template <class T>
const dds::Topic<T>& TopicFor(NetNode& node, int partition = 0) {
  if constexpr (std::is_same_v<T, wire::GameSpec>) return node.game_spec;
  if constexpr (std::is_same_v<T, wire::Tick>) return node.tick;
  if constexpr (std::is_same_v<T, wire::AgentAction>) return node.action;
  if constexpr (std::is_same_v<T, wire::Transition>) return node.transition;
  if constexpr (std::is_same_v<T, wire::ReinforcementBatch>) return node.reinforcement_of(partition);
  if constexpr (std::is_same_v<T, wire::AutomatonShard>) return node.shard;
  if constexpr (std::is_same_v<T, wire::StoreStats>) return node.store_stats;
  if constexpr (std::is_same_v<T, wire::WalkerHeartbeat>) return node.heartbeat;
  if constexpr (std::is_same_v<T, wire::WalkerAssignment>) return node.assignment;
  if constexpr (std::is_same_v<T, wire::EpisodeReport>) return node.episode_report;
}

template <class Variant>
struct WriterSet;
template <class... T>
struct WriterSet<std::variant<T...>> {
  using BatchWriter = dds::Writer<wire::ReinforcementBatch>;
  NetNode* node = nullptr;
  std::tuple<std::unique_ptr<dds::Writer<T>>...> writers;
  // Store partitions 1.. of a partitioned run: their own reinforcement topics.
  std::map<int, std::unique_ptr<BatchWriter>> partition_writers;

  void open(NetNode& n, const std::vector<Topic>& topics) {
    node = &n;
    ((std::find(topics.begin(), topics.end(), TopicOfType<T>()) != topics.end()
          ? void(std::get<std::unique_ptr<dds::Writer<T>>>(writers) = std::make_unique<dds::Writer<T>>(TopicFor<T>(n)))
          : void()),
     ...);
  }
  // A role that writes reinforcements writes to every partition of the run:
  // the writers are created as soon as the run's GameSpec says how many, so
  // they are matched before the first batch.
  void open_partitions(int partitions) {
    if (std::get<std::unique_ptr<BatchWriter>>(writers) == nullptr) return;
    for (int p = 1; p < partitions; ++p) batch_writer(p);
  }
  BatchWriter& batch_writer(int partition) {
    if (partition == 0) return *std::get<std::unique_ptr<BatchWriter>>(writers);
    auto& writer = partition_writers[partition];
    if (writer == nullptr) writer = std::make_unique<BatchWriter>(node->reinforcement_of(partition));
    return *writer;
  }
  void write(const Payload& payload) {
    std::visit(
        [&](const auto& sample) {
          using S = std::decay_t<decltype(sample)>;
          auto& writer = std::get<std::unique_ptr<dds::Writer<S>>>(writers);
          LAMAS_CHECK(writer != nullptr, "a role publishes only on the topics it writes");
          if constexpr (std::is_same_v<S, wire::ReinforcementBatch>) {
            LAMAS_CHECK(sample.partition() < static_cast<std::uint32_t>(protocol::kMaxPartitions),
                        "a batch is addressed to a store partition");
            batch_writer(static_cast<int>(sample.partition())).write(sample);
          } else {
            writer->write(sample);
          }
        },
        payload);
  }
  // True when writing `payload` can neither create a writer nor wait, so
  // that DDS's receive thread may do it: creating an endpoint there deadlocks
  // (that thread holds the receiver's lock that creation takes), and a
  // keep-all writer whose history is full waits for acknowledgements that
  // only that thread would read (for up to kMaxBlocking, then the sample is
  // lost). Asking Fast DDS whether all is acknowledged instead cost 18 % of
  // the main job's speed; handing the batch writes over costs nothing
  // measurable (docs/dds-figures.md, 22 Dec).
  bool writes_at_once(const Payload& payload) const {
    return std::visit(
        [&](const auto& sample) {
          using S = std::decay_t<decltype(sample)>;
          const dds::Writer<S>* writer = std::get<std::unique_ptr<dds::Writer<S>>>(writers).get();
          if constexpr (std::is_same_v<S, wire::ReinforcementBatch>) {
            if (sample.partition() != 0) {
              const auto it = partition_writers.find(static_cast<int>(sample.partition()));
              writer = it == partition_writers.end() ? nullptr : it->second.get();
            }
          }
          return writer != nullptr && writer->native().get_qos().history().kind !=
                                          eprosima::fastdds::dds::KEEP_ALL_HISTORY_QOS;
        },
        payload);
  }
  // Waits until every matched reader acknowledged the writers' samples.
  void flush(std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    const auto left = [&] {
      return dds::ToDuration(std::max(std::chrono::milliseconds(0), std::chrono::duration_cast<std::chrono::milliseconds>(
                                                                       deadline - std::chrono::steady_clock::now())));
    };
    std::apply([&](auto&... w) { ((w != nullptr ? void(w->native().wait_for_acknowledgments(left())) : void()), ...); },
               writers);
    for (auto& [partition, w] : partition_writers) w->native().wait_for_acknowledgments(left());
  }
};

template <class Variant>
struct ChannelMaker;
template <class... T>
struct ChannelMaker<std::variant<T...>> {
  static void open(NetNode& node, const std::vector<Topic>& topics, int partition,
                   std::vector<std::unique_ptr<Channel>>& out) {
    ((std::find(topics.begin(), topics.end(), TopicOfType<T>()) != topics.end()
          ? void(out.push_back(std::make_unique<ReaderChannel<T>>(TopicFor<T>(node, partition))))
          : void()),
     ...);
  }
};

// Which roles DDS's receive thread serves (RoleHost::Impl::serve_received):
// one thread hand-off fewer per sample (docs/dds-figures.md, 22 Dec). Not the
// walkers: their work is writing batches, which are never written on that
// thread (WriterSet::writes_at_once), so every pass would be handed over.
bool ServedOnReceiveThread(protocol::RoleKind kind) {
  return kind == protocol::RoleKind::kReferee || kind == protocol::RoleKind::kStore ||
         kind == protocol::RoleKind::kAgent;
}

}  // namespace

Time SteadyNow() { return std::chrono::steady_clock::now().time_since_epoch(); }

namespace {
// How long to sleep at `now` for a role whose next timer is `next`: until
// then, and at most `at_most`. In nanoseconds: cast to whole milliseconds, a
// timer less than 1 ms ahead became a 0 ms wait, i.e. a spin until it was due.
Time WaitFor(Time next, Time now, Time at_most) {
  return next == protocol::kNever ? at_most : std::min(std::max(Time(0), next - now), at_most);
}
}  // namespace

class RoleHost::Impl {
 public:
  Impl(NetNode& node, protocol::RoleKind kind, std::string prefix, protocol::PartitionId seat)
      : served_on_receive_(ServedOnReceiveThread(kind)),
        prefix_(std::move(prefix)),
        trace_(HopTrace::FromEnvironment(prefix_)) {
    writers_.open(node, protocol::TopicsWrittenBy(kind));
    ChannelMaker<Payload>::open(node, protocol::TopicsReadBy(kind, seat.count), seat.index, channels_);
    for (const auto& c : channels_) {
      c->trace_into(trace_);
      c->listen(served_on_receive_ ? std::function<void()>([this] { serve_received(); }) : nullptr);
      loop_.attach(c->reader());
      if (c->topic() == Topic::kAction) actions_ = &c->reader();
      if (c->topic() == Topic::kGameSpec) {
        c->observe = [this](const Payload& p) {
          const auto& spec = std::get<wire::GameSpec>(p);
          if (spec.partitions() > static_cast<std::uint32_t>(protocol::kMaxPartitions)) return;
          // Not on the receive thread (writes_at_once): the service thread
          // opens them before it serves again.
          if (on_receive_thread_) {
            partitions_to_open_ = static_cast<int>(spec.partitions());
          } else {
            writers_.open_partitions(static_cast<int>(spec.partitions()));
          }
        };
      }
    }
  }

  RunEnd run(Role& role, StopSource& stop, const Handlers& handlers) {
    if (served_on_receive_) return run_serving_on_receive(role, stop, handlers);
    StopScope scope(stop, loop_);
    handlers_ = &handlers;
    role_ = &role;  // no listener serves it: only this thread passes
    role.start(SteadyNow(), out_);
    execute(role, out_, handlers);
    bool more = false;
    while (!role.finished()) {
      const Time wait =
          more ? Time(0) : WaitFor(role.next_timer(), SteadyNow(), std::chrono::milliseconds(200));
      if (loop_.wait(wait).stopped) return RunEnd::kStopped;
      trace_.mark(HopTrace::Event::kWake);
      more = pass();
      serve_status_and_timer(role, out_, handlers);
    }
    writers_.flush(std::chrono::milliseconds(3000));
    return RunEnd::kFinished;
  }

 private:
  // The role served on DDS's receive thread (ServedOnReceiveThread): a sample
  // is taken and its effects written on the thread that received it, without
  // waking this one. This thread serves what that one could not: a sample
  // that arrived while the role was busy, the timers, the matched-writer
  // counts, and the rest of a pass handed over (serve_received).
  RunEnd run_serving_on_receive(Role& role, StopSource& stop, const Handlers& handlers) {
    StopScope scope(stop, loop_);
    Serving serving(*this);
    serving.take();
    handlers_ = &handlers;
    role_ = &role;
    role.start(SteadyNow(), out_);
    bool more = true;  // what arrived before role_ was set
    RunEnd end = RunEnd::kFinished;
    for (;;) {
      // Holding busy_ (taken, or handed over with the pass's effects left).
      if (failure_) std::rethrow_exception(std::exchange(failure_, nullptr));
      if (const int partitions = partitions_to_open_.exchange(0))
        writers_.open_partitions(partitions);
      execute(role, out_, handlers);
      if (more || missed_.exchange(false)) more = pass();
      serve_status_and_timer(role, out_, handlers);
      const bool done = role.finished();
      const Time next = role.next_timer();
      serving.release();
      if (done) break;
      if (!more && !missed_) {
        const Time now = SteadyNow();
        // At most 20 ms, so that a stop is seen soon (the WaitSet is not waited on).
        const Time wait = WaitFor(next, now, kStopCheck);
        planned_wake_ = (now + wait).count();
        {
          std::unique_lock<std::mutex> lock(wake_mutex_);
          wake_.wait_for(lock, wait, [&] { return missed_.load() || rearm_; });
          rearm_ = false;
        }
        planned_wake_ = protocol::kNever.count();
      }
      if (loop_.wait(Time(0)).stopped) {
        end = RunEnd::kStopped;
        break;
      }
      serving.take();
    }
    serving.end();
    if (failure_)
      std::rethrow_exception(std::exchange(failure_, nullptr));  // thrown as the run ended
    if (end == RunEnd::kFinished) writers_.flush(std::chrono::milliseconds(3000));
    return end;
  }

  // The service thread's hold on busy_ while it serves on the receive
  // thread's side. However the run ends (finished, stopped, or an exception),
  // no pass is under way on the receive thread once it has, and none starts.
  class Serving {
   public:
    explicit Serving(Impl& host) : host_(host) {}
    ~Serving() { end(); }
    void take() {
      host_.acquire();
      holding_ = true;
    }
    void release() {
      holding_ = false;
      host_.busy_ = false;
    }
    void end() {
      if (std::exchange(ended_, true)) return;
      if (!holding_) take();  // a pass under way on the receive thread ends first
      host_.role_ = nullptr;
      host_.out_.effects.clear();  // a stopped role's handed-over effects are dropped
      release();
    }

   private:
    Impl& host_;
    bool holding_ = false;
    bool ended_ = false;
  };

  // On DDS's receive thread, after a sample arrived.
  void serve_received() {
    if (role_.load() == nullptr) return;  // not serving (yet, or any more)
    bool idle = false;
    if (!busy_.compare_exchange_strong(idle, true)) {
      // The service thread (or this thread, writing to one of its own
      // readers) is serving: it makes another pass before it sleeps.
      notify([&] { missed_ = true; });
      return;
    }
    if (role_.load() == nullptr) {  // the run ended after the check above
      busy_ = false;
      return;
    }
    on_receive_thread_ = true;
    bool more = false;
    try {
      more = pass();
    } catch (...) {
      failure_ = std::current_exception();  // the service thread throws it
    }
    on_receive_thread_ = false;
    if (failure_ || !out_.effects.empty() || partitions_to_open_ != 0) {
      // An effect this thread must not carry out (execute), writers to open
      // or a failure: busy_ stays taken, and the service thread goes on.
      notify([&] {
        handed_over_ = true;
        missed_ = true;
      });
      return;
    }
    const Role& role = *role_.load();
    // A timer the pass brought forward (an async store's next publication)
    // wakes the service thread, which sleeps until the old one.
    const bool sooner = role.next_timer() < Time(planned_wake_.load());
    const bool finished = role.finished();
    busy_ = false;
    // Only then: a wake-up is what serving here saves.
    if (more || finished) {
      notify([&] { missed_ = true; });
    } else if (sooner) {
      notify([&] { rearm_ = true; });
    }
  }

  template <class Change>
  void notify(Change change) {
    {
      std::lock_guard<std::mutex> lock(wake_mutex_);
      change();
    }
    wake_.notify_one();
  }

  // One pass over every channel by the thread that serves the role (holding
  // busy_ when listeners serve it too). True when a channel
  // may have more. On the receive thread it stops at an effect that thread
  // must not carry out (left in out_; serve_received hands it over).
  bool pass() {
    bool more = false;
    Role& role = *role_.load();
    for (const auto& channel : channels_) {
      if (role.finished()) break;
      more |= channel->pump(role, SteadyNow(), out_);
      if (!execute(role, out_, *handlers_)) break;
    }
    return more;
  }

  // Takes busy_: from a pass that handed over, or after a pass under way on
  // the receive thread (one sample's work: microseconds, a whole-table
  // publication at most).
  void acquire() {
    for (bool idle = false;; idle = false) {
      if (handed_over_.exchange(false)) return;
      if (busy_.compare_exchange_weak(idle, true)) return;
      std::this_thread::yield();
    }
  }

  // What both loops do after the samples: the matched writers, then the
  // role's timer when due, and their effects.
  void serve_status_and_timer(Role& role, Outbox& out, const Handlers& handlers) {
    report_matches(role, out);
    if (!role.finished() && role.next_timer() <= SteadyNow()) role.on_timer(SteadyNow(), out);
    execute(role, out, handlers);
  }

  void report_matches(Role& role, Outbox& out) {
    if (actions_ == nullptr) return;
    eprosima::fastdds::dds::SubscriptionMatchedStatus status;
    actions_->native().get_subscription_matched_status(status);
    if (status.current_count == matched_) return;
    matched_ = status.current_count;
    role.on_input(SteadyNow(), protocol::WritersMatched{Topic::kAction, matched_}, out);
  }

  // Carries out the effects in order. False when it stopped, on the receive
  // thread, before a write that could wait there (WriterSet::writes_at_once):
  // that effect and the rest stay in `out`.
  bool execute(Role& role, Outbox& out, const Handlers& handlers) {
    std::size_t done = 0;
    for (; done < out.effects.size(); ++done) {
      const Effect& effect = out.effects[done];
      if (const auto* payload = std::get_if<Payload>(&effect)) {
        if (on_receive_thread_ && !writers_.writes_at_once(*payload)) break;
        const bool shard = protocol::TopicOf(*payload) == Topic::kShard;  // only shard writes are timed
        const Time before = shard ? SteadyNow() : Time{};
        trace_.note(HopTrace::Event::kSend, *payload);
        writers_.write(*payload);
        trace_.note(HopTrace::Event::kWrite, *payload);
        if (shard) shard_writes_ += SteadyNow() - before;
        if (handlers.published) handlers.published(*payload);
      } else if (const auto* line = std::get_if<protocol::LogLine>(&effect)) {
        std::cerr << prefix_ << ": " << line->text << std::endl;
      } else if (const auto* write = std::get_if<protocol::CheckpointWrite>(&effect)) {
        LAMAS_CHECK(handlers.checkpoint != nullptr, "a role that checkpoints has a checkpoint handler");
        trace_.mark(HopTrace::Event::kCheckpoint);
        handlers.checkpoint(*write);
        trace_.mark(HopTrace::Event::kCheckpointDone);
      } else if (const auto* finished = std::get_if<protocol::RunFinished>(&effect)) {
        if (handlers.finished) handlers.finished(*finished);
      }
    }
    out.effects.erase(out.effects.begin(), out.effects.begin() + static_cast<std::ptrdiff_t>(done));
    if (!out.effects.empty()) return false;
    if (shard_writes_ > Time(0) && !role.finished()) {
      role.on_input(SteadyNow(), protocol::WriteCost{Topic::kShard, shard_writes_}, out);
      LAMAS_CHECK(out.effects.empty(), "a write cost is taken in without effects");
    }
    shard_writes_ = Time(0);
    return true;
  }

  static constexpr Time kStopCheck = std::chrono::milliseconds(20);
  const bool served_on_receive_;
  // Serving on the receive thread: whoever holds busy_ serves the role.
  std::atomic<bool> busy_{false};
  std::atomic<bool> missed_{false};       // a sample arrived while busy: pass again
  std::atomic<bool> handed_over_{false};  // busy_ passed to the service thread
  std::atomic<int> partitions_to_open_{0};
  bool on_receive_thread_ = false;  // the busy_ holder is the receive thread
  std::exception_ptr failure_;      // thrown on the receive thread, for the service thread
  std::mutex wake_mutex_;
  std::condition_variable wake_;
  bool rearm_ = false;  // under wake_mutex_: a sooner timer
  std::atomic<Role*> role_{nullptr};  // the role run (and served, while set)
  std::atomic<std::int64_t> planned_wake_{protocol::kNever.count()};
  const Handlers* handlers_ = nullptr;
  Outbox out_;
  Time shard_writes_{};
  std::string prefix_;
  HopTrace trace_;
  WriterSet<Payload> writers_;
  std::vector<std::unique_ptr<Channel>> channels_;
  const dds::ReaderBase* actions_ = nullptr;
  int matched_ = -1;
  dds::WaitSetLoop loop_;
};

RoleHost::RoleHost(NetNode& node, protocol::RoleKind kind, std::string log_prefix, protocol::PartitionId seat)
    : impl_(std::make_unique<Impl>(node, kind, std::move(log_prefix), seat)) {}
RoleHost::~RoleHost() = default;
RunEnd RoleHost::run(protocol::Role& role, StopSource& stop, const Handlers& handlers) {
  return impl_->run(role, stop, handlers);
}

}  // namespace lamas::net
