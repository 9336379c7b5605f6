#include "services/lamas/launch_resume.hpp"

#include <csignal>
#include <filesystem>
#include <fstream>
#include <set>

#include "common/automata/probability_table.hpp"
#include "common/core/error.hpp"
#include "common/experiments/json_writer.hpp"
#include "common/experiments/train_outputs.hpp"
#include "common/net/process_group.hpp"
#include "common/persistence/checkpoint.hpp"
#include "common/persistence/checkpoint_table.hpp"
#include "common/protocol/partition_map.hpp"
#include "common/protocol/referee_report.hpp"
#include "common/protocol/run_position.hpp"
#include "services/lamas/launch_command.hpp"

namespace lamas {
namespace {

namespace fs = std::filesystem;

// A word as the shell reads it back.
std::string ShellWord(const std::string& word) {
  if (!word.empty() && word.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-./=:@,+") ==
                           std::string::npos) {
    return word;
  }
  std::string quoted = "'";
  for (char c : word) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

std::string InterruptedJson(const proto::StoreCheckpoint& c, const TrainRequest& request, const std::string& out) {
  JsonWriter json;
  json.begin_object("interruption")
      .field("episodes_finished", static_cast<std::int64_t>(c.episodes_size()))
      .field("episodes_requested", request.config.episodes)
      .field("checkpoint_step", static_cast<std::int64_t>(c.step()))
      .field("resume_command", ResumeCommand(out))
      .end_object();
  return json.str();  // "interruption":{...}, a member for SummaryJson's extra_json
}

// Over several partitions each partition's own automata come from its own
// checkpoint (partition 0's file holds only its part as it is now). A
// partition without a checkpoint leaves its part as partition 0 knew it.
void RestorePartitions(const std::string& out, const protocol::RunSpec& spec, ProbabilityTable& table) {
  const protocol::PartitionMap map(spec);
  for (int p = 1; p < spec.partitions; ++p) {
    std::string why;
    const std::optional<proto::StoreCheckpoint> c = LoadLatestCheckpoint(
        LaunchCheckpointPath(out, p, spec.partitions), &why,
        [&](const proto::StoreCheckpoint& k) { return ValidateAgainst(k, table, spec.game_hash); });
    if (!c) continue;
    const protocol::AutomatonRange own = map.automata(p);
    RestoreAutomata(*c, static_cast<AutomatonId>(own.first), static_cast<AutomatonId>(own.end), table);
  }
}

}  // namespace

std::vector<std::string> GivenLaunchArgs(const CLI::App& sub) {
  static const std::set<std::string> kNotKept = {"--out", "--resume", "--dry-run", "--help"};
  std::vector<std::string> args;
  for (const CLI::Option* option : sub.get_options()) {
    const std::string name = option->get_name();
    if (option->count() == 0 || kNotKept.count(name) > 0) continue;
    if (option->get_expected_max() == 0) {  // a flag
      args.push_back(name);
      continue;
    }
    if (option->results().empty()) args.push_back(name);
    for (const std::string& value : option->results()) {
      args.push_back(name);
      if (!value.empty()) args.push_back(value);  // --security without DIR reads as ""
    }
  }
  return args;
}

std::string LaunchArgsPath(const std::string& out) { return (fs::path(out) / "launch.args").string(); }

void SaveLaunchArgs(const std::string& out, const std::vector<std::string>& args) {
  std::ofstream file(LaunchArgsPath(out), std::ios::trunc);
  for (const std::string& a : args) file << a << "\n";
  if (!file) throw UsageError("--out " + out + ": cannot write " + LaunchArgsPath(out));
}

std::vector<std::string> LoadLaunchArgs(const std::string& out) {
  std::ifstream file(LaunchArgsPath(out));
  if (!file) throw UsageError("--resume " + out + ": no launch to resume there (" + LaunchArgsPath(out) + " is missing)");
  std::vector<std::string> args;
  for (std::string line; std::getline(file, line);) args.push_back(line);
  return args;
}

void RefuseFinishedRun(const std::string& out, int stores, std::int64_t episodes) {
  std::string why;
  const std::optional<proto::StoreCheckpoint> c = LoadLatestCheckpoint(LaunchCheckpointPath(out, 0, stores), &why);
  if (c && c->episodes_size() >= episodes) {
    throw UsageError("--resume " + out + ": the run there has finished (" + std::to_string(c->episodes_size()) + " of " +
                     std::to_string(episodes) + " episodes); nothing to resume");
  }
}

std::string ResumeCommand(const std::string& out) {
  return ShellWord(net::ExecutableDir() + "/lamas") + " launch --resume " + ShellWord(out);
}

std::string KeepInterruptedWork(const std::string& out, int stores, const TrainRequest& request,
                                protocol::RunMode mode, int signal, double wall_seconds) {
  const std::string by = signal == SIGINT ? "SIGINT" : signal == SIGTERM ? "SIGTERM" : "signal " + std::to_string(signal);
  std::string why;
  std::optional<proto::StoreCheckpoint> c = LoadLatestCheckpoint(LaunchCheckpointPath(out, 0, stores), &why);
  if (!c) {
    return "lamas launch: interrupted by " + by + " before the store's first checkpoint; nothing to keep in " + out +
           "\n";
  }
  const protocol::RunSpec spec =
      protocol::MakeRunSpec(request.game, request.config, request.seed, mode, c->run_id(), stores);
  ProbabilityTable table(*spec.game);
  RestoreTable(*c, table);
  RestorePartitions(out, spec, table);
  std::vector<EpisodeMetrics> episodes;
  for (const proto::EpisodeRecord& r : c->episodes()) episodes.push_back(protocol::FromRecord(r, spec.game->num_agents()));
  RunOutcome outcome = protocol::FinishOutcome(*spec.game, std::move(episodes), {}, table);
  TrainReport report = protocol::MakeTrainReport(spec, std::move(outcome), wall_seconds, /*track_nash=*/false);
  report.interrupted = true;
  WriteTrainOutputs(out, report, InterruptedJson(*c, request, out));
  std::string text = "lamas launch: interrupted by " + by + "; stopped every process. Kept in " + out + ": " +
                     std::to_string(c->episodes_size()) + " of " + std::to_string(request.config.episodes) +
                     " episodes (episodes.csv, summary.json marked interrupted), the store's checkpoint at step " +
                     std::to_string(c->step()) + "\n";
  if (mode == protocol::RunMode::kLockstep) {
    text += "lamas launch: to resume: " + ResumeCommand(out) + "\n";
  } else {
    text += "lamas launch: an async run cannot be resumed (its steps are not a function of the seed)\n";
  }
  return text;
}

}  // namespace lamas
