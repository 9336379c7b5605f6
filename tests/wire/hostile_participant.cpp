// lamas-hostile: a test participant that attacks the automata store over DDS
// (issue 5, "Bad input" and "Security"). It is a test binary, not a service.
//
//   --attack bad-input  waits for the run's GameSpec, then sends every kind of
//                       bad batch of bad_batches.hpp in turn, as fast as the
//                       reliable topic takes them (or --rate per second), and
//                       checks the table invariants (design section 4) on
//                       every shard sample it receives, until the run's final
//                       EpisodeReport or --seconds.
//   --attack valid      sends well-formed batches for --run-id/--game-hash (it
//                       may be unable to read the GameSpec: an intruder) and
//                       counts the shards it manages to read, for --seconds.
// Prints one JSON object on stdout: what it sent by kind, what the store's
// StoreStats said last, the shards checked and any invariant violation, and
// whether its writer and readers could be created at all (access control may
// refuse them).
#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <iostream>
#include <map>
#include <optional>
#include <thread>

#include "common/protocol/shard_view.hpp"
#include "common/experiments/json_writer.hpp"
#include "common/net/net_node.hpp"
#include "common/protocol/spec_gate.hpp"
#include "common/protocol/store_core.hpp"
#include "tests/wire/bad_batches.hpp"

namespace lamas::protocol {}
namespace lamas::net::testing {
using namespace lamas::protocol;  // NOLINT: the roles are built on the protocol core
namespace {

using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;

struct HostileOptions {
  NodeOptions node;
  std::string attack = "bad-input";
  double seconds = 60;
  double rate = 0;  // batches per second, 0: as fast as the topic takes them
  std::uint64_t run_id = 0;
  std::string game_hash;
  std::uint32_t automata = 1;
};

// Every probability vector finite, in [0, 1], summing to 1 within 1e-9.
struct InvariantCheck {
  std::uint64_t shards = 0;
  std::uint64_t automata = 0;
  std::uint64_t violations = 0;
  std::string first_violation;

  void check(const wire::AutomatonShard& shard) {
    ++shards;
    try {
      const protocol::ShardView view(shard);
      for (std::uint32_t a = view.first(); a < view.first() + view.count(); ++a) {
        ++automata;
        double sum = 0;
        bool bad = false;
        for (double p : view.probabilities(a)) {
          bad |= !std::isfinite(p) || p < 0.0 || p > 1.0;
          sum += p;
        }
        if (bad || std::abs(sum - 1.0) > 1e-9) fail("automaton " + std::to_string(a) + " sums to " + std::to_string(sum));
      }
    } catch (const std::exception& e) {
      fail(e.what());
    }
  }
  void fail(const std::string& what) {
    if (violations++ == 0) first_violation = what;
  }
};

template <class Entity, class Make>
std::optional<Entity> TryCreate(Make make, std::string& refusal) {
  try {
    return make();
  } catch (const std::exception& e) {
    refusal = e.what();
    return std::nullopt;
  }
}

class Hostile {
 public:
  explicit Hostile(const HostileOptions& options) : options_(options), node_(options.node) {
    writer_ = TryCreate<dds::Writer<wire::ReinforcementBatch>>(
        [&] { return dds::Writer<wire::ReinforcementBatch>(node_.reinforcement); }, writer_refusal_);
    shards_ = TryCreate<dds::Reader<wire::AutomatonShard>>(
        [&] { return dds::Reader<wire::AutomatonShard>(node_.shard); }, shards_refusal_);
    stats_ = TryCreate<dds::Reader<wire::StoreStats>>(
        [&] { return dds::Reader<wire::StoreStats>(node_.store_stats); }, stats_refusal_);
    reports_ = TryCreate<dds::Reader<wire::EpisodeReport>>(
        [&] { return dds::Reader<wire::EpisodeReport>(node_.episode_report); }, reports_refusal_);
  }

  // The GameSpec of the run under attack (the first one seen with run id 0).
  std::optional<RunSpec> AwaitSpec(StopSource& stop) {
    dds::Reader<wire::GameSpec> reader(node_.game_spec);
    dds::WaitSetLoop loop;
    StopScope scope(stop, loop);
    loop.attach(reader);
    for (;;) {
      if (loop.wait(std::chrono::milliseconds(200)).stopped) return std::nullopt;
      for (const wire::GameSpec& sample : reader.take()) {
        if (options_.run_id == 0 || sample.run_id() == options_.run_id) return FromGameSpec(sample, "");
      }
    }
  }

  void run(StopSource& stop) {
    started_ = Clock::now();
    if (options_.attack == "bad-input") {
      std::optional<RunSpec> spec = AwaitSpec(stop);
      if (!spec) return;
      spec_ = std::move(*spec);
      flood(stop);
    } else {
      send_valid(stop);
    }
    // The store's last stats (it publishes them when the run ends).
    const Clock::time_point until = Clock::now() + milliseconds(1500);
    while (Clock::now() < until && !stop.requested()) {
      take();
      std::this_thread::sleep_for(milliseconds(20));
    }
    elapsed_ = std::chrono::duration<double>(Clock::now() - started_).count();
  }

  std::string json() const {
    JsonWriter json;
    json.begin_object()
        .field("attack", options_.attack)
        .field("writer_created", writer_.has_value())
        .field("writer_refusal", writer_refusal_)
        .field("shard_reader_created", shards_.has_value())
        .field("shard_reader_refusal", shards_refusal_)
        .field("batches_sent", static_cast<std::int64_t>(sent_))
        .field("batches_refused_by_writer", static_cast<std::int64_t>(write_failures_))
        .field("flood_seconds", flood_seconds_)
        .field("final_report_seen", final_seen_)
        .field("shards_received", static_cast<std::int64_t>(invariants_.shards))
        .field("automata_checked", static_cast<std::int64_t>(invariants_.automata))
        .field("invariant_violations", static_cast<std::int64_t>(invariants_.violations))
        .field("first_violation", invariants_.first_violation)
        .field("stats_seen", last_stats_.has_value());
    // Flat keys (sent_<kind>, expected_<counter>, store_<counter>) so tests read them with JsonField.
    for (const auto& [kind, n] : sent_by_kind_) json.field("sent_" + kind, static_cast<std::int64_t>(n));
    for (const auto& [counter, n] : expected_) json.field("expected_" + counter, static_cast<std::int64_t>(n));
    if (last_stats_) {
      json.field("store_batches", static_cast<std::int64_t>(last_stats_->batches()))
          .field("store_applied", static_cast<std::int64_t>(last_stats_->applied()))
          .field("store_version", static_cast<std::int64_t>(last_stats_->version()))
          .field("store_rejected", static_cast<std::int64_t>(RejectedTotal(*last_stats_)));
      for (const auto& [kind, n] : RejectedByKind(*last_stats_)) {
        json.field("store_" + std::string(kind), static_cast<std::int64_t>(n));
      }
    }
    json.end_object();
    return json.str();
  }

 private:
  bool out_of_time() const {
    return std::chrono::duration<double>(Clock::now() - started_).count() >= options_.seconds;
  }

  void take() {
    if (shards_) {
      for (const wire::AutomatonShard& shard : shards_->take()) invariants_.check(shard);
    }
    if (stats_) {
      for (wire::StoreStats& s : stats_->take()) last_stats_ = std::move(s);
    }
    if (reports_ && spec_) {
      for (const wire::EpisodeReport& r : reports_->take()) final_seen_ |= IsFinalReport(*spec_, r);
    }
  }

  void pace(std::uint64_t n) const {
    if (options_.rate <= 0) return;
    std::this_thread::sleep_until(started_ + std::chrono::duration_cast<Clock::duration>(
                                                 std::chrono::duration<double>(static_cast<double>(n) / options_.rate)));
  }

  void send(const wire::ReinforcementBatch& batch) {
    if (writer_->write(batch)) {
      ++sent_;
    } else {
      ++write_failures_;
    }
  }

  void flood(StopSource& stop) {
    if (!writer_) return;
    BadBatchMaker maker(*spec_, "hostile-" + std::to_string(::getpid()));
    const Clock::time_point from = Clock::now();
    for (std::uint64_t n = 0; !stop.requested() && !final_seen_ && !out_of_time(); ++n) {
      const auto kind = static_cast<BadKind>(n % kBadKindCount);
      if (kind == BadKind::kFutureStep && spec_->mode != RunMode::kLockstep) continue;
      const wire::ReinforcementBatch batch = maker.make(kind, n / kBadKindCount);
      const std::uint64_t before = sent_;
      send(batch);
      if (sent_ > before) {
        ++sent_by_kind_[KindName(kind)];
        expected_[CounterName(kind)] += RejectionsCounted(kind, batch);
      }
      take();
      pace(n + 1);
    }
    flood_seconds_ = std::chrono::duration<double>(Clock::now() - from).count();
  }

  void send_valid(StopSource& stop) {
    const Clock::time_point from = Clock::now();
    for (std::uint64_t n = 0; !stop.requested() && !out_of_time(); ++n) {
      if (writer_) {
        wire::ReinforcementBatch batch;
        batch.source("intruder-" + std::to_string(::getpid()));
        batch.run_id(options_.run_id);
        batch.game_hash(options_.game_hash);
        batch.step(0);
        batch.batch(n);
        for (std::uint32_t a = 0; a < options_.automata; ++a) {
          wire::Reinforcement r;
          r.automaton(a);
          r.action(0);
          r.beta(0.0);  // a full reward: would move the table at once if applied
          batch.reinforcements().push_back(r);
        }
        send(batch);
        ++sent_by_kind_["valid"];
      }
      take();
      std::this_thread::sleep_for(milliseconds(options_.rate > 0 ? static_cast<int>(1000 / options_.rate) : 10));
    }
    flood_seconds_ = std::chrono::duration<double>(Clock::now() - from).count();
  }

  HostileOptions options_;
  NetNode node_;
  std::optional<dds::Writer<wire::ReinforcementBatch>> writer_;
  std::optional<dds::Reader<wire::AutomatonShard>> shards_;
  std::optional<dds::Reader<wire::StoreStats>> stats_;
  std::optional<dds::Reader<wire::EpisodeReport>> reports_;
  std::string writer_refusal_, shards_refusal_, stats_refusal_, reports_refusal_;
  std::optional<RunSpec> spec_;
  InvariantCheck invariants_;
  std::optional<wire::StoreStats> last_stats_;
  std::map<std::string, std::uint64_t> sent_by_kind_;
  std::map<std::string, std::uint64_t> expected_;
  std::uint64_t sent_ = 0;
  std::uint64_t write_failures_ = 0;
  bool final_seen_ = false;
  double flood_seconds_ = 0;
  double elapsed_ = 0;
  Clock::time_point started_ = Clock::now();
};

}  // namespace
}  // namespace lamas::net::testing

int main(int argc, char** argv) {
  using lamas::net::testing::HostileOptions;
  CLI::App app{"lamas-hostile: a test participant that sends the automata store bad or unauthorised input"};
  HostileOptions o;
  lamas::net::AddNodeFlags(app, o.node);
  app.add_option("--attack", o.attack, "bad-input | valid")->check(CLI::IsMember({"bad-input", "valid"}));
  app.add_option("--seconds", o.seconds, "stop after this long")->capture_default_str();
  app.add_option("--rate", o.rate, "batches per second (0: as fast as the topic takes them)")->capture_default_str();
  app.add_option("--run-id", o.run_id, "bad-input: attack this run (0: the first seen); valid: the run id to claim");
  app.add_option("--game-hash", o.game_hash, "valid: the game hash to claim");
  app.add_option("--automata", o.automata, "valid: reinforce automata 0..N-1 in each batch")->capture_default_str();
  return lamas::net::ServiceMain("lamas-hostile", app, argc, argv, [&](lamas::net::StopSource& stop) {
    lamas::net::testing::Hostile hostile(o);
    hostile.run(stop);
    std::cout << hostile.json() << std::endl;
    return lamas::net::RunEnd::kFinished;
  });
}
