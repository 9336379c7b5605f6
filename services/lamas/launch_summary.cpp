#include "services/lamas/launch_summary.hpp"

#include <google/protobuf/struct.pb.h>
#include <google/protobuf/util/json_util.h>

#include <algorithm>
#include <sstream>
#include <utility>
#include <vector>

#include "common/core/error.hpp"
#include "common/core/number_text.hpp"
#include "common/protocol/machines.hpp"
#include "common/protocol/run_spec.hpp"
#include "services/lamas/train_summary.hpp"

namespace lamas {
namespace {

using google::protobuf::Struct;
using google::protobuf::Value;

// Read access to a parsed JSON object; a missing or null key reads as `otherwise`.
class JsonObject {
 public:
  explicit JsonObject(const Struct& object) : object_(object) {}
  double number(const std::string& key, double otherwise = 0.0) const {
    const auto it = object_.fields().find(key);
    return it != object_.fields().end() && it->second.has_number_value() ? it->second.number_value() : otherwise;
  }
  bool has_number(const std::string& key) const {
    const auto it = object_.fields().find(key);
    return it != object_.fields().end() && it->second.has_number_value();
  }
  bool flag(const std::string& key) const {
    const auto it = object_.fields().find(key);
    return it != object_.fields().end() && it->second.has_bool_value() && it->second.bool_value();
  }
  std::string text(const std::string& key) const {
    const auto it = object_.fields().find(key);
    return it != object_.fields().end() && it->second.has_string_value() ? it->second.string_value() : "";
  }
  JsonObject object(const std::string& key) const {
    const auto it = object_.fields().find(key);
    return JsonObject(it != object_.fields().end() && it->second.has_struct_value() ? it->second.struct_value()
                                                                                 : Struct::default_instance());
  }
  const Struct& raw() const { return object_; }

 private:
  const Struct& object_;
};

SummaryFigures FiguresOf(const JsonObject& s) {
  SummaryFigures out;
  TrainFigures& f = out.figures;
  f.runs = static_cast<int>(s.number("runs", 1));
  f.nash_runs = static_cast<int>(s.number("runs_on_nash_path"));
  f.mean_nashconv = s.number("mean_nashconv");
  if (s.has_number("median_episodes_to_nash")) {
    f.to_nash.assign(static_cast<std::size_t>(s.number("runs_reaching_nash", 1)), s.number("median_episodes_to_nash"));
    f.median_to_nash = s.number("median_episodes_to_nash");
    f.p10_to_nash = s.number("p10_episodes_to_nash");
    f.p90_to_nash = s.number("p90_episodes_to_nash");
  }
  f.la_updates = static_cast<std::int64_t>(s.number("la_updates"));
  f.la_updates_per_second = s.number("la_updates_per_second");
  out.wall_seconds = s.number("wall_seconds");
  out.speed_context = "over DDS";
  out.peak_rss_bytes = static_cast<std::int64_t>(s.number("peak_rss_bytes"));
  return out;
}

// An async store that applied less than this share of the updates the steps
// call for was not fed by its walkers in time.
constexpr double kKeptUpShare = 0.99;

std::string Milliseconds(double us) { return RoundedText(us / 1e3, 3) + " ms"; }

// "store 1, walker-0 2", or "none".
std::string Restarts(const std::map<std::string, int>& restarts) {
  std::string text;
  for (const auto& [role, n] : restarts) {
    if (n > 0) text += (text.empty() ? "" : ", ") + role + " " + std::to_string(n);
  }
  return text.empty() ? "none" : text;
}

// The largest peak resident set among the processes ("processes" of
// summary.json), with its role, in place of the referee's own.
void UseLargestProcess(const JsonObject& processes, SummaryFigures& figures) {
  std::string role;
  double peak = 0.0;
  int count = 0;
  for (const auto& [name, value] : processes.raw().fields()) {
    if (!value.has_struct_value()) continue;
    ++count;
    const double bytes = JsonObject(value.struct_value()).number("peak_rss_bytes");
    if (bytes > peak) peak = bytes, role = name;
  }
  if (role.empty()) return;
  figures.peak_rss_bytes = static_cast<std::int64_t>(peak);
  figures.memory_context = "(" + role + ", the largest of " + std::to_string(count) + " processes)";
}

// "9.1 s: store 4.2, referee 2.0, agent-1 0.4, ...": each process's CPU
// seconds ("processes" of summary.json), largest first.
std::string CpuLine(const JsonObject& processes) {
  std::vector<std::pair<double, std::string>> cpu;
  double total = 0.0;
  for (const auto& [name, value] : processes.raw().fields()) {
    if (!value.has_struct_value()) continue;
    const JsonObject process(value.struct_value());
    if (!process.has_number("cpu_seconds")) continue;
    cpu.emplace_back(process.number("cpu_seconds"), name);
    total += cpu.back().first;
  }
  if (cpu.empty()) return "";
  std::sort(cpu.begin(), cpu.end(), [](const auto& x, const auto& y) { return x.first > y.first; });
  std::string text = RoundedText(total, 3) + " s in " + std::to_string(cpu.size()) + " processes:";
  for (std::size_t i = 0; i < cpu.size(); ++i) {
    text += (i == 0 ? " " : ", ") + cpu[i].second + " " + RoundedText(cpu[i].first, 2);
  }
  return text;
}

}  // namespace

std::string LaunchHumanSummary(const LaunchSummaryInput& in) {
  Struct parsed;
  if (!google::protobuf::util::JsonStringToMessage(in.summary_json, &parsed).ok()) {
    throw UsageError("the referee's summary.json cannot be read");
  }
  const JsonObject summary(parsed);
  const JsonObject dds = summary.object("dds");
  std::ostringstream text;
  text << SummaryHeadline(*in.request, 1) << "\n";
  SummaryFigures figures = FiguresOf(summary);
  UseLargestProcess(summary.object("processes"), figures);
  text << SummaryFigureLines(figures);
  const double stores = dds.number("store_partitions");
  text << SummaryLabel("network") << dds.text("mode") << ", "
       << (stores > 1 ? RoundedText(stores, 3) + " store partitions, " : "")
       << RoundedText(dds.number("steps_per_second"), 3)
       << " steps/s, agent round trip p50 " << Milliseconds(dds.number("agent_round_trip_us_p50")) << " (p99 "
       << Milliseconds(dds.number("agent_round_trip_us_p99")) << ")\n";
  if (const std::string cpu = CpuLine(summary.object("processes")); !cpu.empty()) {
    text << SummaryLabel("cpu") << cpu << "\n";
  }
  text << SummaryLabel("walkers") << static_cast<int>(dds.number("walkers_max")) << " took part ("
       << in.walkers_asked << " asked for); restarts: " << Restarts(in.restarts) << "\n";
  // Async: the steps call for la_updates; the walkers may not keep up (lockstep
  // computes every one, the store itself when no walker holds a group).
  if (dds.text("mode") == protocol::ModeName(protocol::RunMode::kAsync) &&
      figures.figures.la_updates > 0) {
    const double applied = dds.number("store_applied");
    const double called_for = static_cast<double>(figures.figures.la_updates);
    text << SummaryLabel("applied") << RoundedText(applied / 1e6, 3) << " M of the "
         << RoundedText(called_for / 1e6, 3) << " M updates the steps call for ("
         << RoundedText(100.0 * applied / called_for, 3) << "%)"
         << (applied < kKeptUpShare * called_for ? ": the walkers did not keep up with the steps"
                                                 : "");
    // Each wait that ran out stalled the agents (StoreConfig::walker_lag_wait).
    if (const double waits = dds.number("store_walker_wait_timeouts"); waits > 0) {
      text << "; " << static_cast<long long>(waits)
           << (waits == 1 ? " agent update" : " agent updates") << " waited the whole "
           << protocol::WalkerLagWaitText() << " for the walkers (see the store's log)";
    }
    text << "\n";
  }
  if (dds.has_number("resumed_at_step") && dds.number("resumed_at_step") >= 0) {
    const bool replayed = dds.flag("resumed_episodes_replayed");
    text << SummaryLabel("resumed") << "at step " << static_cast<long long>(dds.number("resumed_at_step"))
         << (replayed ? " (the episodes before it replayed in process to judge their Nash path)\n"
                      : " (the Nash path is judged from there on)\n");
  }
  text << SummaryLabel("table") << "sha256 " << summary.text("table_sha256") << "\n";
  text << SummaryLabel("outputs")
       << (in.out.empty() ? "none (no --out)" : in.out + " (episodes.csv, summary.json, policy.txt, policy.tsv, logs/)")
       << "\n";
  return text.str();
}

}  // namespace lamas
