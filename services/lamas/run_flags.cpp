#include "services/lamas/run_flags.hpp"

#include <charconv>
#include <thread>

#include "common/algorithms/dummy_agents.hpp"
#include "common/automata/s_model.hpp"
#include "common/core/error.hpp"
#include "common/core/number_text.hpp"
#include "common/games/registry.hpp"

namespace lamas {
namespace {

int ParseCount(const std::string& flag, const std::string& text, int min) {
  const std::optional<long long> v = ParseInteger(text);
  if (!v || *v < min || *v > std::numeric_limits<int>::max()) {
    throw UsageError(flag + " must be an integer >= " + std::to_string(min) + ", got " + text);
  }
  return static_cast<int>(*v);
}

double SchemeB(const RunFlags& f, double a) {
  if (f.scheme == "lri") return 0.0;
  if (f.scheme == "lrp") return a;
  if (f.scheme == "lrep") return f.epsilon * a;
  throw UsageError("--scheme must be one of lri, lrp, lrep; got '" + f.scheme + "'");
}

}  // namespace

void AddRunFlags(CLI::App& command, RunFlags& f, bool with_runs) {
  const RunConfig defaults;
  command.add_option("--game", f.game, "built-in game, .textproto or .grid file")->capture_default_str();
  for (const ConfigField& field : ConfigFields()) {
    const std::string flag = "--" + std::string(field.name);
    const std::string name(field.name);
    if (field.kind == FieldKind::kSwitch) {
      command.add_flag_callback(flag, [&f, name] { f.given[name] = "true"; }, std::string(field.help));
      continue;
    }
    command.add_option_function<std::string>(flag, [&f, name](const std::string& v) { f.given[name] = v; },
                                             std::string(field.help))
        ->default_str(field.get(defaults));
  }
  command.add_option("--seed", f.seed, "randomness seed, 0 .. 2^64-1")->capture_default_str();
  command.add_option("--scheme", f.scheme, "lri|lrp|lrep: set --b from --a (lrep: b = epsilon a)");
  command.add_option("--epsilon", f.epsilon, "L_R-eP factor: b = epsilon a")->capture_default_str();
  if (with_runs) {
    command.add_option("--runs", f.runs, "independent runs, >= 1")->capture_default_str();
    command.add_option("--threads", f.threads, "runs at once (0: every core, divided by --threads-per-run)")
        ->capture_default_str();
    command.add_option("--threads-per-run", f.threads_per_run,
                       "threads splitting each run's steps (large games; outputs are the same for any count)")
        ->capture_default_str();
  }
}

RunConfig ConfigAsGiven(const RunFlags& f) {
  RunConfig c;
  for (const auto& [name, text] : f.given) {
    const ConfigField* field = FindConfigField(name);
    LAMAS_CHECK(field != nullptr, "a run flag without a field: " + name);
    field->set(c, text);
  }
  if (!f.scheme.empty()) c.b = SchemeB(f, c.a);
  return c;
}

RunConfig ToRunConfig(const RunFlags& f, const MarkovGame& game) {
  RunConfig c = ConfigAsGiven(f);
  c.dummy_states = ResolveDummyStates(game, c.dummy_states);
  ValidateScheme(LinearScheme{c.a, c.b});
  return c;
}

std::uint64_t ParseSeed(const std::string& text, const std::string& flag) {
  std::uint64_t value = 0;
  const auto result = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || result.ec != std::errc() || result.ptr != text.data() + text.size()) {
    throw UsageError(flag + " must be an integer in 0..18446744073709551615, got " + text);
  }
  return value;
}

TrainRequest ToTrainRequest(const RunFlags& f) {
  TrainRequest request;
  request.seed = ParseSeed(f.seed);
  request.runs = ParseCount("--runs", f.runs, 1);
  const int threads = ParseCount("--threads", f.threads, 0);
  request.threads_per_run = ParseCount("--threads-per-run", f.threads_per_run, 1);
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  request.threads = threads == 0 ? std::max(1, cores / request.threads_per_run) : threads;
  CheckTotalThreads(request.threads, request.threads_per_run);
  request.game = LoadGame(f.game);
  request.config = ToRunConfig(f, *request.game);
  return request;
}

std::vector<std::string> IgnoredFlagWarnings(const RunFlags& f, const RunConfig& config) {
  std::vector<std::string> warnings;
  for (const ConfigField& field : ConfigFields()) {
    if (f.given.count(std::string(field.name)) == 0 || field.used_by_algorithm(config.algorithm)) continue;
    warnings.push_back("--" + std::string(field.name) + " has no effect with --algorithm " + config.algorithm +
                       " (used by: " + std::string(field.used_by) + ")");
  }
  if (!f.scheme.empty() && !FindConfigField("b")->used_by_algorithm(config.algorithm)) {
    warnings.push_back("--scheme has no effect with --algorithm " + config.algorithm);
  }
  return warnings;
}

std::vector<std::string> RunConfigArgs(const std::string& game, std::uint64_t seed, const RunConfig& config) {
  std::vector<std::string> args = {"--game", game, "--seed", std::to_string(seed)};
  const RunConfig defaults;
  for (const ConfigField& field : ConfigFields()) {
    const std::string value = field.get(config);
    if (value == field.get(defaults)) continue;
    args.push_back("--" + std::string(field.name));
    if (field.kind != FieldKind::kSwitch) args.push_back(value);
  }
  return args;
}

}  // namespace lamas
