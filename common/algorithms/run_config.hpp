// File: run_config.hpp
// Every parameter of a run (RunConfig) and its one declaration: the table of
// ConfigFields. Everything that names, prints, parses or checks a parameter
// derives from the table, so a new parameter is one line here:
//   * the flags of `lamas train`, `lamas launch`, `lamas-referee`
//     (services/lamas/run_flags.cpp),
//   * the run on the wire (GameSpec.parameters) and in the store's checkpoint
//     (common/protocol/run_spec.cpp),
//   * the "config" object of summary.json (common/experiments/train_outputs.cpp),
//   * the role command lines of `lamas launch`,
//   * the warning for a flag the chosen algorithm does not read.
// A field's `name` is its flag without the dashes ("max-steps") and its key in
// all of those; its `parameter` is RunConfig's member ("max_steps"), which the
// engine's ParameterErrors name. Values travel as text: integers in decimal,
// doubles as their shortest round-trip text (exact), choices by name.
//
//   RunConfig c;
//   FindConfigField("K")->set(c, "2.5");          // throws ParameterError("K", ...)
//   ConfigParameters p = ToParameters(c);         // {{"algorithm","proposed"}, ...}
//   RunConfig same = FromParameters(p, "GameSpec");
#pragma once

#include <functional>
#include <limits>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace lamas {

enum class Normalization { kImmediate, kCumulative };
enum class DummyMode { kAnchored, kWalking };
enum class StartMode { kFixed, kRandom };

// Every parameter of a run; each algorithm reads the ones it uses.
struct RunConfig {
  std::string algorithm = "proposed";
  int episodes = 1000;
  int max_steps = 100;
  // Learning automata (design S1-S6).
  double a = 0.05;
  double b = 0.0;
  double K = 1.0;
  double K_growth = 0.0;  // Experiment 9: K += K_growth after every episode
  int dummy_states = -1;  // -1 = maximum (m - 1)
  DummyMode dummy_mode = DummyMode::kAnchored;
  Normalization normalization = Normalization::kImmediate;
  StartMode start = StartMode::kFixed;
  // Q-learning baselines (issue 3).
  double alpha = 0.1;        // <= 0 means 1 / n(s, a)
  double gamma = 0.99;
  double epsilon = 0.1;      // online epsilon-greedy; < 0 means 1 / (1 + n(s))
  bool explore_uniform = false;  // offline protocol: uniform random actions
  std::string nash_selection = "first";  // first | second | best-expected
  double disagreement = 0.0;             // Nash bargaining disagreement point
};

enum class FieldKind { kInt, kDouble, kText, kChoice, kSwitch };

// The accepted numbers: [min, max], either end open or absent (infinite).
struct Range {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_open = false;
  bool max_open = false;

  bool contains(double v) const;
  // "must be >= 1", "must be in (0, 1]"; "" when every number is accepted.
  std::string words() const;
};

struct ConfigField {
  std::string_view name;       // the flag without "--"; the key on the wire, in checkpoints, JSON
  std::string_view parameter;  // RunConfig's member, as ParameterError names it
  std::string_view help;
  FieldKind kind;
  std::vector<std::string_view> choices;  // kChoice: the names, in enum order
  Range range;                 // kInt, kDouble
  std::string_view used_by;    // the algorithms that read it, space-separated; "" = all
  std::function<std::string(const RunConfig&)> get;        // the value as text
  std::function<void(RunConfig&, std::string_view)> set;   // parses and checks; throws ParameterError

  bool used_by_algorithm(std::string_view algorithm) const;
};

// The table, in RunConfig's order.
const std::vector<ConfigField>& ConfigFields();
const ConfigField* FindConfigField(std::string_view name);
const ConfigField* FieldOfParameter(std::string_view parameter);

using ConfigParameters = std::vector<std::pair<std::string, std::string>>;  // (name, text)

// Every field, in table order.
ConfigParameters ToParameters(const RunConfig& config);
// Needs every field exactly once. Throws UsageError naming the parameter:
// "<context>: unknown parameter 'x'", "<context>: missing parameter 'x'",
// "<context>: parameter 'a' must be in (0, 1], got 0".
RunConfig FromParameters(const ConfigParameters& parameters, const std::string& context);

// The name of the first field whose text differs, or "" when none does.
std::string FirstDifference(const RunConfig& x, const RunConfig& y);

// The message of a refusal as the CLI shows it: a ParameterError naming a
// field is rewritten with its flag ("--max-steps must be >= 1, got 0").
std::string FlagMessage(const std::exception& error);

}  // namespace lamas
