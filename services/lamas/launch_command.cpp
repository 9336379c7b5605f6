// `lamas launch`: the whole networked topology as separate processes on this
// machine, supervised until the run ends or Ctrl-C.
#include "services/lamas/launch_command.hpp"

#include <algorithm>
#include <charconv>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <thread>

#include "common/core/error.hpp"
#include "common/core/number_text.hpp"
#include "common/dds/reader.hpp"
#include "common/dds/signal_stop.hpp"
#include "common/dds/waitset_loop.hpp"
#include "common/experiments/json_writer.hpp"
#include "common/experiments/progress.hpp"
#include "common/experiments/train_outputs.hpp"
#include "common/net/net_node.hpp"
#include "common/net/process_group.hpp"
#include "common/net/run_directory.hpp"
#include "common/protocol/machines.hpp"
#include "common/protocol/run_spec.hpp"
#include "services/lamas/cli_words.hpp"
#include "services/lamas/commands.hpp"
#include "services/lamas/launch_checks.hpp"
#include "services/lamas/launch_metrics.hpp"
#include "services/lamas/launch_resume.hpp"
#include "services/lamas/launch_summary.hpp"

namespace lamas {
namespace {

namespace fs = std::filesystem;
using std::chrono::milliseconds;

std::string Number(double value) { return ShortestText(value); }

}  // namespace

std::string ChildCommand::line() const {
  std::string text = program;
  for (const std::string& a : args) text += " " + a;
  return text;
}

std::string LaunchCheckpointPath(const std::string& out, int partition, int partitions) {
  const std::string name = partitions == 1 ? "store.ckpt" : "store-" + std::to_string(partition) + ".ckpt";
  return (fs::path(out) / name).string();
}

ChildFate DecideChildFate(const net::ChildExit& e, int restarts_so_far, int max_restarts) {
  if (!e.signaled && e.code == 0) return ChildFate::kDone;
  if (!e.signaled && e.code == kUsageExitCode) return ChildFate::kRefused;
  return restarts_so_far < max_restarts ? ChildFate::kRestart : ChildFate::kFailed;
}

std::vector<ChildCommand> LaunchPlan(const LaunchOptions& o, int num_agents) {
  std::vector<std::string> node = {"--domain", std::to_string(o.domain)};
  if (!o.run_name.empty()) node.insert(node.end(), {"--run", o.run_name});
  if (!o.profile.empty()) node.insert(node.end(), {"--dds-profile", o.profile});
  if (!o.security.empty()) node.insert(node.end(), {"--security", o.security});
  const auto with_node = [&](std::vector<std::string> extra) {
    std::vector<std::string> args = node;
    args.insert(args.end(), extra.begin(), extra.end());
    return args;
  };
  std::vector<ChildCommand> plan;
  for (int p = 0; p < o.stores; ++p) {
    std::vector<std::string> store = node;
    store.insert(store.end(), {"--checkpoint", LaunchCheckpointPath(o.out, p, o.stores)});
    if (o.stores > 1) store.insert(store.end(), {"--partition", protocol::PartitionText({p, o.stores})});
    if (o.checkpoint_every_steps >= 0) {
      store.insert(store.end(), {"--checkpoint-every-steps", std::to_string(o.checkpoint_every_steps)});
    }
    if (o.checkpoint_every_seconds >= 0) {
      store.insert(store.end(), {"--checkpoint-every-seconds", Number(o.checkpoint_every_seconds)});
    }
    if (o.checkpoint_sync_seconds >= 0) {
      store.insert(store.end(), {"--checkpoint-sync-seconds", Number(o.checkpoint_sync_seconds)});
    }
    if (o.full_checkpoint_every_steps > 0) {
      store.insert(store.end(), {"--full-checkpoint-every-steps",
                                 std::to_string(o.full_checkpoint_every_steps)});
    }
    if (o.max_walker_lag != protocol::kMaxWalkerLag) {
      store.insert(store.end(), {"--max-walker-lag", std::to_string(o.max_walker_lag)});
    }
    if (o.walker_pace != protocol::kWalkerPace)
      store.insert(store.end(), {"--walker-pace", Number(o.walker_pace)});
    plan.push_back({o.stores == 1 ? "store" : "store-" + std::to_string(p), "lamas-store", store});
  }
  std::vector<std::string> referee = {"--mode", o.mode};
  const std::vector<std::string> run = RunConfigArgs(o.run.game, ParseSeed(o.run.seed), ConfigAsGiven(o.run));
  referee.insert(referee.end(), run.begin(), run.end());
  if (!o.out.empty()) referee.insert(referee.end(), {"--out", o.out});
  // Over several partitions the run position is in partition 0's checkpoint.
  if (o.stores > 1) referee.insert(referee.end(), {"--stores", std::to_string(o.stores)});
  referee.insert(referee.end(), {"--resume-from", LaunchCheckpointPath(o.out, 0, o.stores), "--quiet"});
  if (o.wait_walkers > 0) referee.insert(referee.end(), {"--wait-walkers", std::to_string(o.wait_walkers)});
  if (o.start_grace_s >= 0) referee.insert(referee.end(), {"--start-grace", Number(o.start_grace_s)});
  plan.push_back({"referee", "lamas-referee", with_node(referee)});
  for (int i = 0; i < num_agents; ++i) {
    std::vector<std::string> agent = {"--agent", std::to_string(i)};
    if (o.max_staleness >= 0) agent.insert(agent.end(), {"--max-staleness", std::to_string(o.max_staleness)});
    plan.push_back({"agent-" + std::to_string(i), "lamas-agent", with_node(agent)});
  }
  std::vector<std::string> walker = node;
  if (o.walker_pace != protocol::kWalkerPace)
    walker.insert(walker.end(), {"--sweeps-per-step", Number(o.walker_pace)});
  const bool async = protocol::ParseMode(o.mode, "--mode") == protocol::RunMode::kAsync;
  const int nice = o.walker_nice >= 0 ? o.walker_nice : (async ? kAsyncWalkerNice : 0);
  if (nice > 0) walker.insert(walker.end(), {"--nice", std::to_string(nice)});
  for (int w = 0; w < o.walkers; ++w) plan.push_back({"walker-" + std::to_string(w), "lamas-walker", walker});
  if (o.metrics_port > 0) AssignMetricsPorts(plan, o.metrics_port, o.metrics_address);
  return plan;
}

namespace {

// Draws a progress bar from the referee's EpisodeReport samples.
class LaunchProgress {
 public:
  LaunchProgress(const LaunchOptions& o, int episodes)
      : node_(net::NodeOptions{o.domain, o.profile, o.security, /*security_role=*/"", o.run_name}), reports_(node_.episode_report),
        bar_("episodes", episodes, true) {
    loop_.attach(reports_);
  }
  void poll() {
    if (loop_.wait(milliseconds(0)).empty()) return;
    for (const wire::EpisodeReport& r : reports_.take()) {
      const long episode = static_cast<long>(r.episode()) + 1;
      if (episode > shown_) bar_.advance(episode - shown_);
      shown_ = std::max(shown_, episode);
    }
  }

 private:
  net::NetNode node_;
  dds::Reader<wire::EpisodeReport> reports_;
  dds::WaitSetLoop loop_;
  ProgressBar bar_;
  long shown_ = 0;
};

using RestartCounts = std::map<std::string, int>;

std::string ProcessesJson(const net::ProcessGroup& group, const RestartCounts& restarts) {
  JsonWriter json;
  json.begin_object();
  for (const auto& [name, exit] : group.exits()) {
    const auto it = restarts.find(name);
    json.begin_object(name)
        .field("exit_code", exit.code)
        .field("peak_rss_bytes", exit.peak_rss_bytes)
        .field("cpu_seconds", exit.cpu_seconds, kMeasuredDigits)
        .field("restarts", it == restarts.end() ? 0 : it->second)
        .end_object();
  }
  json.end_object();
  return json.str();
}

// Appends "processes" to the referee's summary.json and returns the object.
std::string AmendSummary(const std::string& out, const net::ProcessGroup& group, const RestartCounts& restarts) {
  const fs::path path = fs::path(out) / "summary.json";
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  std::string summary = text.str();
  const auto close = summary.find_last_of('}');
  if (close == std::string::npos) throw UsageError("the referee wrote no summary in " + path.string());
  summary = CompactJson(summary.substr(0, close)) + ",\"processes\":" + ProcessesJson(group, restarts) + "}";
  std::ofstream(path, std::ios::trunc) << IndentJson(summary) << "\n";
  return summary;
}

struct TempDir {
  std::string path;
  ~TempDir() {
    std::error_code error;
    if (!path.empty()) fs::remove_all(path, error);
  }
};

std::string HowItEnded(const net::ChildExit& e) {
  return e.signaled ? "killed by signal " + std::to_string(e.code - 128) : "exited with code " + std::to_string(e.code);
}

// A child to start again once its predecessor has left the domain: the peers
// drop a dead participant only when its lease expires, and a successor that
// appears before that (same host, same participant id and ports) is not
// reliably matched by Fast DDS 2.9.
struct PendingRestart {
  net::ChildExit exit;
  const ChildCommand* command;
  std::chrono::steady_clock::time_point due;
};

// restart: on-failure, for every pending restart that is due.
void RestartDue(const LaunchOptions& o, std::vector<PendingRestart>& pending, const std::string& logs,
                net::ProcessGroup& group, RestartCounts& restarts) {
  const auto now = std::chrono::steady_clock::now();
  for (auto it = pending.begin(); it != pending.end();) {
    if (it->due > now) {
      ++it;
      continue;
    }
    const ChildCommand& c = *it->command;
    const int n = ++restarts[c.name];
    const pid_t pid = group.start(c.name, net::ExecutableDir() + "/" + c.program, c.args,
                                  logs + "/" + c.name + ".log", /*append_log=*/true);
    std::cerr << "lamas launch: " << c.name << " (pid " << it->exit.pid << ") " << HowItEnded(it->exit)
              << "; restarted as pid " << pid << " after " << o.restart_delay_s << " s (restart " << n << " of "
              << o.max_restarts << ")" << std::endl;
    it = pending.erase(it);
  }
}

// Runs the plan until the referee ends for good; returns its exit code (128 +
// signal when interrupted). Throws UsageError when another child fails and
// cannot be restarted.
int Supervise(const LaunchOptions& o, const std::vector<ChildCommand>& plan, const std::string& logs,
              net::ProcessGroup& group, dds::SignalStop& signals, int episodes, RestartCounts& restarts) {
  const std::string bin = net::ExecutableDir();
  std::map<std::string, const ChildCommand*> by_name;
  for (const ChildCommand& c : plan) {
    group.start(c.name, bin + "/" + c.program, c.args, logs + "/" + c.name + ".log");
    by_name[c.name] = &c;
  }
  std::unique_ptr<LaunchProgress> progress;
  if (!o.quiet && ProgressBar::StderrIsTerminal()) progress = std::make_unique<LaunchProgress>(o, episodes);
  std::vector<PendingRestart> pending;
  for (;;) {
    if (signals.received() != 0) return 128 + signals.received();
    RestartDue(o, pending, logs, group, restarts);
    for (const net::ChildExit& e : group.reap()) {
      const auto done = restarts.find(e.name);
      const ChildFate fate = DecideChildFate(e, done == restarts.end() ? 0 : done->second, o.max_restarts);
      const std::string why = RoleErrorLine(logs + "/" + e.name + ".log");
      const std::string what = e.name + " " + HowItEnded(e) + (why.empty() ? "" : ": " + why);
      switch (fate) {
        case ChildFate::kRestart: {
          const auto delay = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
              std::chrono::duration<double>(o.restart_delay_s));
          pending.push_back({e, by_name.at(e.name), std::chrono::steady_clock::now() + delay});
          break;
        }
        case ChildFate::kRefused: throw UsageError(what + " (a refusal: not restarted)");
        case ChildFate::kFailed:
          throw RuntimeFailure(what + " (after " + std::to_string(o.max_restarts) + " restarts)");
        case ChildFate::kDone:
          if (e.name == "referee") return 0;
          break;
      }
    }
    if (progress) progress->poll();
    std::this_thread::sleep_for(milliseconds(progress ? 20 : 50));
  }
}

void RunLaunch(LaunchOptions o) {
  const TrainRequest request = ToTrainRequest(o.run);
  const protocol::RunMode mode = protocol::ParseMode(o.mode, "--mode");
  protocol::MakeRunSpec(request.game, request.config, request.seed, mode, 1, o.stores);
  std::vector<std::string> warnings = IgnoredFlagWarnings(o.run, request.config);
  if (mode == protocol::RunMode::kLockstep && o.max_staleness >= 0) {
    warnings.push_back("--max-staleness has no effect with --mode lockstep");
  }
  if (mode == protocol::RunMode::kLockstep && o.max_walker_lag != protocol::kMaxWalkerLag) {
    warnings.push_back("--max-walker-lag has no effect with --mode lockstep");
  }
  if (mode == protocol::RunMode::kLockstep && o.walker_pace != protocol::kWalkerPace) {
    warnings.push_back("--walker-pace has no effect with --mode lockstep");
  }
  if (o.wait_walkers > o.walkers) {
    warnings.push_back("--wait-walkers " + std::to_string(o.wait_walkers) + " with --walkers " +
                       std::to_string(o.walkers) + ": step 0 waits for walkers started elsewhere");
  }
  for (const std::string& warning : warnings) std::cerr << "lamas launch: warning: " << warning << "\n";
  CheckLaunchInputs(o);  // before any process starts
  if (!o.dry_run) {
    if (const auto warning = SocketBufferWarning(*request.game, o.profile)) {
      std::cerr << "lamas launch: warning: " << *warning << "\n";
    }
  }
  if (o.metrics_port > 0 && !o.dry_run) {
    RefuseBusyMetricsPorts(LaunchPlan(o, request.game->num_agents()), o.metrics_port, o.metrics_address);
  }
  TempDir temp;
  // --dry-run without --out names the directory a real launch would make.
  if (o.out.empty() && o.dry_run) o.out = "/tmp/lamas-launch-XXXXXX";
  if (o.out.empty() && !o.dry_run) {
    char pattern[] = "/tmp/lamas-launch-XXXXXX";
    if (::mkdtemp(pattern) == nullptr) throw UsageError("cannot create a temporary directory");
    temp.path = o.out = pattern;
  }
  if (o.secure && o.security.empty()) {  // fresh keys for this run only (kept for its resumption)
    o.security = o.out + "/security";
    if (!o.dry_run && !(o.resuming && fs::exists(o.security))) net::MakeSecurityDir(o.security);
  }
  if (!o.run_name.empty()) net::CheckRunName(o.run_name);
  if (o.run_name.empty() && !o.dry_run) o.run_name = net::FreshRunName();
  if (!o.dry_run) net::RefuseRunInUse(net::NodeOptions{o.domain, o.profile, o.security, "", o.run_name});
  const std::vector<ChildCommand> plan = LaunchPlan(o, request.game->num_agents());
  if (o.dry_run) {
    for (const ChildCommand& c : plan) std::cout << c.line() << "\n";
    return;
  }
  const std::string logs = o.out + "/logs";
  if (std::error_code error; !fs::create_directories(logs, error) && error) {
    throw UsageError("--out " + o.out + ": cannot create " + logs + ": " + error.message());
  }
  // A new run: a checkpoint left by an earlier launch into this directory
  // must not be resumed by this one's store or referee.
  if (!o.resuming) {
    for (int p = 0; p < o.stores; ++p) {
      const std::string path = LaunchCheckpointPath(o.out, p, o.stores);
      for (const std::string& stale : {path, path + ".prev"}) {
        std::error_code ignored;
        fs::remove(stale, ignored);
      }
    }
    if (temp.path.empty()) SaveLaunchArgs(o.out, o.given_args);
  }
  dds::SignalStop signals([] {});
  net::ProcessGroup group;
  int code = 1;
  RestartCounts restarts;
  const auto started = std::chrono::steady_clock::now();
  try {
    code = Supervise(o, plan, logs, group, signals, request.config.episodes, restarts);
  } catch (...) {
    group.stop_all(milliseconds(3000));
    net::CleanZombieShm();
    throw;
  }
  // After the final EpisodeReport every child ends by itself.
  const bool clean = code == 0 && [&] {
    for (const std::string& name : group.running_names()) {
      if (!group.wait_for(name, milliseconds(5000))) return false;
    }
    return true;
  }();
  if (!group.stop_all(milliseconds(5000)) || !clean) net::CleanZombieShm();
  if (code != 0) {
    if (code > 128) {
      if (o.stores > 1 && mode == protocol::RunMode::kAsync) {
        std::cerr << "lamas launch: interrupted; stopped every process (an async run over several store "
                     "partitions follows no run position, so nothing is kept for --resume)\n";
      } else if (temp.path.empty()) {
        std::cerr << KeepInterruptedWork(o.out, o.stores, request, mode, code - 128,
                                         std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count());
      } else {
        std::cerr << "lamas launch: interrupted; stopped every process (nothing kept: no --out)\n";
      }
      throw Interrupted{code - 128};
    }
    throw UsageError("lamas-referee exited with code " + std::to_string(code) + ": " +
                     RoleErrorLine(logs + "/referee.log"));
  }
  const std::string summary = AmendSummary(o.out, group, restarts);
  if (o.json) {
    std::cout << summary << std::endl;
  } else if (!o.quiet) {
    std::cout << LaunchHumanSummary({&request, o.walkers, summary, restarts, temp.path.empty() ? o.out : ""});
  }
}

}  // namespace

namespace {

// Every flag of `lamas launch` but --resume, into `o`; returns --security's option.
CLI::Option* AddLaunchFlags(CLI::App* launch, const std::shared_ptr<LaunchOptions>& o) {
  AddRunFlags(*launch, o->run, /*with_runs=*/false);
  launch->add_option("--mode", o->mode, "lockstep (bit-identical to lamas train) | async")->capture_default_str();
  launch->add_option("--walkers", o->walkers, "dummy-walker processes")->capture_default_str()->check(AtLeast(0));
  launch->add_option("--stores", o->stores,
                     "store processes the table is split over by state (each serves one partition; issue 14)")
      ->capture_default_str()
      ->check(InRange(1, protocol::kMaxPartitions));
  launch->add_option("--start-grace", o->start_grace_s,
                     "seconds step 0 waits for walkers when --wait-walkers is 0 (default 2)")
      ->check(AtLeast(0));
  launch->add_option("--wait-walkers", o->wait_walkers,
                     "walkers that must hold dummy groups before step 0, these or ones started elsewhere "
                     "(0: whoever is there after the referee's start grace)")
      ->capture_default_str()
      ->check(AtLeast(0));
  launch
      ->add_option("--max-staleness", o->max_staleness,
                   "async: steps the store's table may lag behind the agents, whose own updates "
                   "are always in theirs (default 0)")
      ->check(AtLeast(0));
  launch
      ->add_option(
          "--max-walker-lag", o->max_walker_lag,
          "async: steps of dummy work the store's table may lack when an agent's update goes in: "
          "the agents' update waits (at most " +
              protocol::WalkerLagWaitText() + ") for slower walkers (-1: never waits)")
      ->capture_default_str()
      ->check(AtLeast(-1));
  launch->add_option("--walker-pace", o->walker_pace,
                     "async: sweeps over its groups each walker may make per real step (0: no cap)")
      ->capture_default_str()
      ->check(AtLeast(0));
  launch
      ->add_option("--walker-nice", o->walker_nice,
                   "the walkers' CPU priority, lowered by N (nice(2); default: async " +
                       std::to_string(kAsyncWalkerNice) + ", lockstep 0)")
      ->check(InRange(0, 19));
  launch->add_option("--domain", o->domain, "DDS domain id")->capture_default_str()->check(InRange(0, 232));
  launch->add_option("--run", o->run_name, "the run's name on the domain, its DDS partition (default: a fresh one)")
      ->type_name("NAME");
  launch->add_option("--dds-profile,--profile", o->profile,
                     "Fast DDS XML profile for every process (default: loopback)");
  CLI::Option* secure = launch->add_option(
      "--security,--secure", o->security,
      "DDS Security for every process with the keys in DIR (scripts/make_certs.sh DIR); without DIR, "
      "fresh keys in OUT/security");
  secure->expected(0, 1)->type_name("[DIR]");
  launch->add_option("--out", o->out, "write episodes.csv, summary.json, policy.txt/.tsv and logs/ here");
  launch->add_flag("--json", o->json, "print the summary as one JSON object on stdout");
  launch->add_flag("--quiet", o->quiet, "no progress bar or messages");
  launch->add_flag("--dry-run", o->dry_run, "print each process's command line and exit");
  launch->add_option("--max-restarts", o->max_restarts,
                     "restart a child that dies (signal or non-zero exit other than 2) at most this often")
      ->capture_default_str()
      ->check(AtLeast(0));
  launch->add_option("--restart-delay", o->restart_delay_s,
                     "seconds before a dead child is restarted (a little over the DDS lease, so its peers "
                     "have dropped the dead participant)")
      ->capture_default_str()
      ->check(AtLeast(0));
  launch->add_option("--checkpoint-every-steps", o->checkpoint_every_steps,
                     "the store's checkpoint interval in steps (default: lockstep 1, async 0)")
      ->check(AtLeast(0));
  launch->add_option("--checkpoint-every-seconds", o->checkpoint_every_seconds,
                     "the store's checkpoint interval in seconds (default: lockstep 0, async 1)")
      ->check(AtLeast(0));
  launch->add_option("--checkpoint-sync-seconds", o->checkpoint_sync_seconds,
                     "fsync the store's checkpoint at most this often (default 1; 0: every one)")
      ->check(AtLeast(0));
  const std::string full_every = "lockstep: the store writes the whole table every N checkpointed steps and logs "
                                 "only each step's changes between (default " +
                                 std::to_string(protocol::kFullCheckpointEverySteps) +
                                 "; 1: the whole table every time)";
  launch->add_option("--full-checkpoint-every-steps", o->full_checkpoint_every_steps, full_every)
      ->check(AtLeast(1));
  launch->add_option("--metrics-port", o->metrics_port,
                     "Prometheus metrics: the store on this port, the referee on the next, then the agents "
                     "and walkers (0: none)")
      ->check(InRange(0, 65535));
  launch->add_option("--metrics-address", o->metrics_address,
                     "the address every metrics port is bound to (default 127.0.0.1)");
  return secure;
}

// The options of the launch whose outputs are in given.resume, read back
// from its launch.args; --quiet, --json and --dry-run may be given again.
LaunchOptions ResumedLaunch(const LaunchOptions& given) {
  CLI::App parser;
  auto o = std::make_shared<LaunchOptions>();
  const CLI::Option* secure = AddLaunchFlags(&parser, o);
  std::vector<std::string> args = LoadLaunchArgs(given.resume);
  std::reverse(args.begin(), args.end());  // CLI11 takes them last first
  try {
    parser.parse(args);
  } catch (const CLI::ParseError& e) {
    throw UsageError("--resume " + given.resume + ": " + LaunchArgsPath(given.resume) + " does not parse: " + e.what());
  }
  o->secure = secure->count() > 0;
  RefuseFinishedRun(given.resume, o->stores, ToTrainRequest(o->run).config.episodes);
  o->out = given.resume;
  o->resuming = true;
  o->quiet = o->quiet || given.quiet;
  o->json = o->json || given.json;
  o->dry_run = given.dry_run;
  return *o;
}

}  // namespace

void AddLaunchCommand(CLI::App& app) {
  auto o = std::make_shared<LaunchOptions>();
  CLI::App* launch = app.add_subcommand("launch", "run the networked system (store, referee, agents, walkers) here");
  const CLI::Option* secure = AddLaunchFlags(launch, o);
  launch->add_option("--resume", o->resume,
                     "continue the interrupted launch whose outputs are in DIR, with its flags (DIR/launch.args)")
      ->type_name("DIR");
  launch->callback([o, secure, launch] {
    if (!o->resume.empty()) {
      const std::vector<std::string> others = GivenLaunchArgs(*launch);
      for (const std::string& flag : others) {
        if (flag != "--quiet" && flag != "--json") {
          throw UsageError("--resume takes the flags of the launch it continues; " + flag + " cannot be given again");
        }
      }
      if (launch->get_option("--out")->count() > 0) throw UsageError("--resume DIR is the output directory; drop --out");
      RunLaunch(ResumedLaunch(*o));
      return;
    }
    o->secure = secure->count() > 0;
    o->given_args = GivenLaunchArgs(*launch);
    RunLaunch(*o);
  });
}

}  // namespace lamas
