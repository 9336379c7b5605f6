// lamas-dds-bench: raw Fast DDS figures between two processes on this host,
// through the lamas DDS layer with the default (loopback: UDP on
// 127.0.0.1) profile and the production QoS table, as the ceiling next to
// which the store's ingest rate is reported. The tool starts its own peer
// process (this executable with --role); Google Benchmark cannot measure
// across processes.
//
//   latency     ping-pong of 64-byte BenchSamples: RTT and RTT/2 percentiles
//   throughput  a peer streams BenchSamples as fast as it can for --seconds;
//               received samples/s (reliable keep-all 256, and best-effort)
//   batch       a peer streams ReinforcementBatches of N reinforcements on the
//               real lamas/reinforcement QoS; received reinforcements/s
//
//   lamas-dds-bench [--json] [--only latency|throughput|batch] [--samples 10000]
//                   [--seconds 3] [--batch-sizes 1,64,1024,4096] [--domain D]
//                   [--dds-profile FILE|NAME@FILE]
#include <algorithm>
#include <chrono>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <CLI/CLI.hpp>

#include "common/dds/dds_error.hpp"
#include "common/dds/reader.hpp"
#include "common/dds/signal_stop.hpp"
#include "common/dds/waitset_loop.hpp"
#include "common/dds/writer.hpp"
#include "tests/dds/support.hpp"

namespace lamas::dds::raw_bench {
namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

constexpr std::chrono::seconds kMatchTimeout{20};
constexpr int kWarmup = 200;

struct Options {
  bool json = false;
  std::string only;
  int samples = 10000;
  double seconds = 3.0;
  std::vector<int> batch_sizes{1, 64, 1024, 4096};
  int domain = testing::ProcessDomain();
  std::string profile;  // resolved file path after main's ResolveProfile
  // Peer side (set by the parent).
  std::string role;
  bool reliable = true;
  int n = 1;
};

TopicPolicy BenchPolicy(bool reliable) {
  TopicPolicy policy = PolicyFor(TopicKind::kBench);
  policy.reliable = reliable;
  return policy;
}

wire::ReinforcementBatch MakeBatch(int n) {
  wire::ReinforcementBatch batch;
  batch.source("bench-source");
  batch.run_id(1);
  batch.reinforcements().resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    batch.reinforcements()[static_cast<std::size_t>(i)].automaton(static_cast<std::uint32_t>(i));
    batch.reinforcements()[static_cast<std::size_t>(i)].beta(0.5);
  }
  return batch;
}

// ---------------------------------------------------------------- peer roles

int RunPong(const Options& options, Participant& participant, WaitSetLoop& loop) {
  Topic<lamas::bench::BenchSample> ping(participant, kBenchPingTopic);
  Topic<lamas::bench::BenchSample> pong(participant, kBenchPongTopic);
  Reader<lamas::bench::BenchSample> reader(ping, BenchPolicy(options.reliable));
  Writer<lamas::bench::BenchSample> writer(pong, BenchPolicy(options.reliable));
  loop.attach(reader);
  while (!loop.wait(1s).stopped) {
    for (const auto& sample : reader.take()) {
      while (!writer.write(sample) && !loop.stopped()) {  // keep-all full: retry
      }
    }
  }
  return 0;
}

// Writes `sample` (stamped with 0, 1, 2, ...) as fast as the writer accepts
// for `seconds`, prints "sent N" once everything is acknowledged, then serves
// until SIGTERM so reliable repairs can finish.
template <class T, class Stamp>
int RunSource(Writer<T>& writer, T sample, Stamp stamp, double seconds, WaitSetLoop& loop) {
  if (!writer.wait_for_readers(1, kMatchTimeout)) return 1;
  std::this_thread::sleep_for(300ms);  // the reader's side of the match
  std::uint64_t sent = 0;
  const auto end = Clock::now() + std::chrono::duration<double>(seconds);
  while (Clock::now() < end && !loop.stopped()) {
    stamp(sample, sent);
    if (writer.write(sample)) ++sent;
  }
  writer.native().wait_for_acknowledgments(ToDuration(10s));
  std::cout << "sent " << sent << std::endl;
  while (!loop.wait(1s).stopped) {
  }
  return 0;
}

int RunPeer(const Options& options, WaitSetLoop& loop) {
  Participant participant(options.domain, ParseProfileSpec(options.profile));
  if (options.role == "pong") return RunPong(options, participant, loop);
  if (options.role == "source") {
    Topic<lamas::bench::BenchSample> topic(participant, kBenchStreamTopic);
    Writer<lamas::bench::BenchSample> writer(topic, BenchPolicy(options.reliable));
    return RunSource(writer, lamas::bench::BenchSample(),
                     [](lamas::bench::BenchSample& s, std::uint64_t seq) { s.seq(seq); }, options.seconds,
                     loop);
  }
  if (options.role == "batch-source") {
    Topic<wire::ReinforcementBatch> topic(participant);
    Writer<wire::ReinforcementBatch> writer(topic);
    return RunSource(writer, MakeBatch(options.n),
                     [](wire::ReinforcementBatch& b, std::uint64_t seq) { b.batch(seq); },
                     options.seconds, loop);
  }
  std::cerr << "unknown --role " << options.role << "\n";
  return 2;
}

testing::ChildProcess StartPeer(const Options& options, const std::string& role, bool reliable,
                                int n = 1) {
  std::ostringstream seconds;
  seconds << options.seconds;
  return testing::ChildProcess(
      "/proc/self/exe",
      {"--role", role, "--domain", std::to_string(options.domain), "--dds-profile", options.profile,
       "--reliability", reliable ? "reliable" : "best-effort", "--seconds", seconds.str(), "--n",
       std::to_string(n)});
}

// ---------------------------------------------------------------- measurements

struct Percentiles {
  double p50 = 0, p90 = 0, p99 = 0, max = 0;  // microseconds
};

Percentiles Summarize(std::vector<double> us) {
  if (us.empty()) return {};
  std::sort(us.begin(), us.end());
  const auto at = [&](double q) {
    return us[std::min(us.size() - 1, static_cast<std::size_t>(q * static_cast<double>(us.size())))];
  };
  return {at(0.50), at(0.90), at(0.99), us.back()};
}

struct LatencyResult {
  bool reliable = true;
  int samples = 0;
  int lost = 0;            // no echo within 1 s
  int write_timeouts = 0;  // ping writes refused (keep-all history full for kMaxBlocking)
  Percentiles rtt;
};

LatencyResult MeasureLatency(const Options& options, bool reliable) {
  Participant participant(options.domain, ParseProfileSpec(options.profile));
  Topic<lamas::bench::BenchSample> ping(participant, kBenchPingTopic);
  Topic<lamas::bench::BenchSample> pong(participant, kBenchPongTopic);
  Writer<lamas::bench::BenchSample> writer(ping, BenchPolicy(reliable));
  Reader<lamas::bench::BenchSample> reader(pong, BenchPolicy(reliable));
  auto peer = StartPeer(options, "pong", reliable);
  if (!writer.wait_for_readers(1, kMatchTimeout) || !reader.wait_for_writers(1, kMatchTimeout)) {
    throw DdsError("latency: the pong peer did not match");
  }
  WaitSetLoop loop;
  loop.attach(reader);
  LatencyResult result{reliable, options.samples, 0, 0, {}};
  std::vector<double> rtt_us;
  lamas::bench::BenchSample sample;
  for (int i = 0; i < kWarmup + options.samples; ++i) {
    sample.seq(static_cast<std::uint64_t>(i));
    const auto start = Clock::now();
    if (!writer.write(sample)) ++result.write_timeouts;
    bool back = false;
    while (!back && Clock::now() - start < 1s) {
      if (!loop.wait(1s).contains(reader)) continue;
      for (const auto& echo : reader.take()) back = back || echo.seq() == sample.seq();
    }
    const double us = std::chrono::duration<double, std::micro>(Clock::now() - start).count();
    if (i < kWarmup) continue;
    if (back) {
      rtt_us.push_back(us);
    } else {
      ++result.lost;
    }
  }
  result.rtt = Summarize(std::move(rtt_us));
  return result;
}

struct StreamResult {
  std::string what;
  bool reliable = true;
  int n = 1;                    // reinforcements per sample (batch only)
  std::uint64_t sent = 0;       // samples
  std::uint64_t received = 0;   // samples
  double seconds = 0;           // first to last received
  double samples_per_s() const { return seconds > 0 ? static_cast<double>(received) / seconds : 0; }
  double loss() const {
    return sent > 0 ? 1.0 - static_cast<double>(received) / static_cast<double>(sent) : 0;
  }
};

// Counts what a source peer streams into `reader`, first to last sample.
template <class T>
StreamResult Sink(Reader<T>& reader, testing::ChildProcess& peer, double seconds) {
  WaitSetLoop loop;
  loop.attach(reader);
  StreamResult result;
  Clock::time_point first, last;
  const auto deadline = Clock::now() + std::chrono::duration<double>(seconds) + kMatchTimeout;
  while (Clock::now() < deadline) {
    if (loop.wait(100ms).contains(reader)) {
      const auto got = reader.take();
      if (!got.empty()) {
        if (result.received == 0) first = Clock::now();
        last = Clock::now();
        result.received += got.size();
      }
    } else if (result.received > 0 && Clock::now() - last > 1s) {
      break;  // the stream has ended
    }
  }
  const std::string line = peer.read_line(kMatchTimeout);
  if (line.rfind("sent ", 0) == 0) result.sent = std::stoull(line.substr(5));
  result.seconds = std::chrono::duration<double>(last - first).count();
  return result;
}

StreamResult MeasureThroughput(const Options& options, bool reliable) {
  Participant participant(options.domain, ParseProfileSpec(options.profile));
  Topic<lamas::bench::BenchSample> topic(participant, kBenchStreamTopic);
  Reader<lamas::bench::BenchSample> reader(topic, BenchPolicy(reliable));
  auto peer = StartPeer(options, "source", reliable);
  StreamResult result = Sink(reader, peer, options.seconds);
  result.what = "throughput";
  result.reliable = reliable;
  return result;
}

StreamResult MeasureBatches(const Options& options, int n) {
  Participant participant(options.domain, ParseProfileSpec(options.profile));
  Topic<wire::ReinforcementBatch> topic(participant);
  Reader<wire::ReinforcementBatch> reader(topic);
  auto peer = StartPeer(options, "batch-source", true, n);
  StreamResult result = Sink(reader, peer, options.seconds);
  result.what = "batch";
  result.n = n;
  return result;
}

// ---------------------------------------------------------------- report

void PrintJson(const Options& options, const std::vector<LatencyResult>& latency,
               const std::vector<StreamResult>& streams) {
  std::cout << std::fixed << std::setprecision(2) << "{\"domain\": " << options.domain
            << ", \"profile\": \"" << options.profile << "\", \"cpus\": "
            << std::thread::hardware_concurrency() << ",\n \"latency\": [";
  for (std::size_t i = 0; i < latency.size(); ++i) {
    const auto& l = latency[i];
    std::cout << (i ? ",\n  " : "\n  ") << "{\"reliable\": " << (l.reliable ? "true" : "false")
              << ", \"payload_bytes\": 64, \"samples\": " << l.samples << ", \"lost\": " << l.lost << ", \"write_timeouts\": " << l.write_timeouts
              << ", \"rtt_us\": {\"p50\": " << l.rtt.p50 << ", \"p90\": " << l.rtt.p90
              << ", \"p99\": " << l.rtt.p99 << ", \"max\": " << l.rtt.max << "}"
              << ", \"half_rtt_us\": {\"p50\": " << l.rtt.p50 / 2 << ", \"p99\": " << l.rtt.p99 / 2
              << "}}";
  }
  std::cout << "],\n \"streams\": [";
  for (std::size_t i = 0; i < streams.size(); ++i) {
    const auto& s = streams[i];
    std::cout << (i ? ",\n  " : "\n  ") << "{\"what\": \"" << s.what << "\", \"reliable\": "
              << (s.reliable ? "true" : "false") << ", \"reinforcements_per_sample\": " << s.n
              << ", \"sent\": " << s.sent << ", \"received\": " << s.received
              << ", \"seconds\": " << s.seconds << ", \"samples_per_s\": " << s.samples_per_s()
              << ", \"reinforcements_per_s\": " << s.samples_per_s() * s.n
              << ", \"loss\": " << std::setprecision(4) << s.loss() << std::setprecision(2) << "}";
  }
  std::cout << "]}\n";
}

void PrintTable(const std::vector<LatencyResult>& latency, const std::vector<StreamResult>& streams) {
  std::cout << std::fixed << std::setprecision(1);
  for (const auto& l : latency) {
    std::cout << "latency " << (l.reliable ? "reliable   " : "best-effort") << " 64 B x "
              << l.samples << ": RTT p50 " << l.rtt.p50 << " us, p90 " << l.rtt.p90 << ", p99 "
              << l.rtt.p99 << ", max " << l.rtt.max << "; RTT/2 p50 " << l.rtt.p50 / 2 << " us, p99 "
              << l.rtt.p99 / 2 << "; lost " << l.lost << " (write timeouts " << l.write_timeouts << ")\n";
  }
  for (const auto& s : streams) {
    std::cout << s.what << " " << (s.reliable ? "reliable   " : "best-effort");
    if (s.what == "batch") std::cout << " N=" << s.n;
    std::cout << ": " << std::setprecision(0) << s.samples_per_s() << " samples/s";
    if (s.what == "batch") std::cout << ", " << s.samples_per_s() * s.n << " reinforcements/s";
    std::cout << std::setprecision(2) << " (sent " << s.sent << ", received " << s.received
              << ", loss " << 100 * s.loss() << " %, " << s.seconds << " s)\n";
  }
}

int RunParent(const Options& options) {
  std::vector<LatencyResult> latency;
  std::vector<StreamResult> streams;
  const auto wanted = [&](const std::string& what) { return options.only.empty() || options.only == what; };
  if (wanted("latency")) {
    for (bool reliable : {true, false}) latency.push_back(MeasureLatency(options, reliable));
  }
  if (wanted("throughput")) {
    for (bool reliable : {true, false}) streams.push_back(MeasureThroughput(options, reliable));
  }
  if (wanted("batch")) {
    for (int n : options.batch_sizes) streams.push_back(MeasureBatches(options, n));
  }
  if (options.json) {
    PrintJson(options, latency, streams);
  } else {
    PrintTable(latency, streams);
  }
  return 0;
}

}  // namespace
}  // namespace lamas::dds::raw_bench

int main(int argc, char** argv) {
  lamas::dds::raw_bench::Options options;
  std::string reliability = "reliable";
  CLI::App app("lamas-dds-bench: raw Fast DDS latency and throughput between two processes");
  app.add_flag("--json", options.json, "print one JSON object");
  app.add_option("--only", options.only, "one measurement")
      ->check(CLI::IsMember({"latency", "throughput", "batch"}));
  app.add_option("--samples", options.samples, "ping-pong round trips")->check(CLI::PositiveNumber);
  app.add_option("--seconds", options.seconds, "duration of each stream")->check(CLI::PositiveNumber);
  app.add_option("--batch-sizes", options.batch_sizes, "reinforcements per batch")->delimiter(',');
  app.add_option("--domain", options.domain, "DDS domain id (default: from the pid)")
      ->check(CLI::Range(0, lamas::dds::kMaxDomainId));
  app.add_option("--dds-profile", options.profile, "FILE or NAME@FILE (default: loopback.xml)");
  app.add_option("--role", options.role, "internal: run as the peer process");
  app.add_option("--reliability", reliability, "internal: peer reliability")
      ->check(CLI::IsMember({"reliable", "best-effort"}));
  app.add_option("--n", options.n, "internal: reinforcements per batch");
  CLI11_PARSE(app, argc, argv);
  options.reliable = reliability == "reliable";
  try {
    const auto selection = lamas::dds::ResolveProfile(options.profile);
    options.profile = selection.name + "@" + selection.file;
    if (options.role.empty()) return lamas::dds::raw_bench::RunParent(options);
    lamas::dds::WaitSetLoop loop;
    lamas::dds::SignalStop signals([&] { loop.stop(); });
    return lamas::dds::raw_bench::RunPeer(options, loop);
  } catch (const lamas::UsageError& error) {
    std::cerr << "lamas-dds-bench: " << error.what() << "\n";
    return lamas::kUsageExitCode;
  }
}
