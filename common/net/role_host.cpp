#include "common/net/role_host.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <cstring>
#include <iostream>
#include <map>
#include <optional>
#include <tuple>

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
  std::function<void(const Payload&)> observe;
};

// The receive thread's time of the first sample since the last take (hop
// traces only: the hand-off from that thread to the service's).
class ArrivalProbe : public eprosima::fastdds::dds::DataReaderListener {
 public:
  void on_data_available(eprosima::fastdds::dds::DataReader*) override {
    std::int64_t none = 0;
    first_.compare_exchange_strong(none, HopTrace::Now());
  }
  std::int64_t take() { return first_.exchange(0); }

 private:
  std::atomic<std::int64_t> first_{0};
};

template <class T>
class ReaderChannel : public Channel {
 public:
  explicit ReaderChannel(const dds::Topic<T>& topic) : reader_(topic) {}
  ~ReaderChannel() override {
    if (trace_ != nullptr && trace_->enabled()) reader_.native().set_listener(nullptr);
  }
  const dds::ReaderBase& reader() const override { return reader_; }
  Topic topic() const override { return TopicOfType<T>(); }

  bool pump(Role& role, Time now, Outbox& out) override {
    const std::int64_t arrived = trace_->enabled() ? probe_.take() : 0;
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
    if (trace.enabled()) reader_.native().set_listener(&probe_, eprosima::fastdds::dds::StatusMask::data_available());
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
  ArrivalProbe probe_;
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

}  // namespace

Time SteadyNow() { return std::chrono::steady_clock::now().time_since_epoch(); }

class RoleHost::Impl {
 public:
  Impl(NetNode& node, protocol::RoleKind kind, std::string prefix, protocol::PartitionId seat)
      : prefix_(std::move(prefix)), trace_(HopTrace::FromEnvironment(prefix_)) {
    writers_.open(node, protocol::TopicsWrittenBy(kind));
    ChannelMaker<Payload>::open(node, protocol::TopicsReadBy(kind, seat.count), seat.index, channels_);
    for (const auto& c : channels_) {
      c->trace_into(trace_);
      loop_.attach(c->reader());
      if (c->topic() == Topic::kAction) actions_ = &c->reader();
      if (c->topic() == Topic::kGameSpec) {
        c->observe = [this](const Payload& p) {
          const auto& spec = std::get<wire::GameSpec>(p);
          if (spec.partitions() <= static_cast<std::uint32_t>(protocol::kMaxPartitions)) {
            writers_.open_partitions(static_cast<int>(spec.partitions()));
          }
        };
      }
    }
  }

  RunEnd run(Role& role, StopSource& stop, const Handlers& handlers) {
    StopScope scope(stop, loop_);
    Outbox out;
    role.start(SteadyNow(), out);
    execute(role, out, handlers);
    bool more = false;
    while (!role.finished()) {
      const Time now = SteadyNow();
      const Time next = role.next_timer();
      Time wait = next == protocol::kNever ? std::chrono::milliseconds(200) : std::max(Time(0), next - now);
      wait = std::min<Time>(wait, std::chrono::milliseconds(200));
      if (more) wait = Time(0);
      // In nanoseconds: cast to whole milliseconds, a timer less than 1 ms
      // ahead became a 0 ms wait, i.e. a spin until it was due.
      if (loop_.wait(wait).stopped) return RunEnd::kStopped;
      trace_.mark(HopTrace::Event::kWake);
      more = false;
      for (const auto& channel : channels_) {
        more |= channel->pump(role, SteadyNow(), out);
        execute(role, out, handlers);
        if (role.finished()) break;
      }
      report_matches(role, out);
      if (!role.finished() && role.next_timer() <= SteadyNow()) role.on_timer(SteadyNow(), out);
      execute(role, out, handlers);
    }
    writers_.flush(std::chrono::milliseconds(3000));
    return RunEnd::kFinished;
  }

 private:
  void report_matches(Role& role, Outbox& out) {
    if (actions_ == nullptr) return;
    eprosima::fastdds::dds::SubscriptionMatchedStatus status;
    actions_->native().get_subscription_matched_status(status);
    if (status.current_count == matched_) return;
    matched_ = status.current_count;
    role.on_input(SteadyNow(), protocol::WritersMatched{Topic::kAction, matched_}, out);
  }

  void execute(Role& role, Outbox& out, const Handlers& handlers) {
    Time shard_writes{};
    for (const Effect& effect : out.effects) {
      if (const auto* payload = std::get_if<Payload>(&effect)) {
        const bool shard = protocol::TopicOf(*payload) == Topic::kShard;  // only shard writes are timed
        const Time before = shard ? SteadyNow() : Time{};
        trace_.note(HopTrace::Event::kSend, *payload);
        writers_.write(*payload);
        trace_.note(HopTrace::Event::kWrite, *payload);
        if (shard) shard_writes += SteadyNow() - before;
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
    out.effects.clear();
    if (shard_writes > Time(0) && !role.finished()) {
      role.on_input(SteadyNow(), protocol::WriteCost{Topic::kShard, shard_writes}, out);
      LAMAS_CHECK(out.effects.empty(), "a write cost is taken in without effects");
    }
  }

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
