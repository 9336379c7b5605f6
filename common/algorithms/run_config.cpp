#include "common/algorithms/run_config.hpp"

#include <cmath>
#include <sstream>

#include "common/core/error.hpp"
#include "common/core/number_text.hpp"

namespace lamas {
namespace {

template <class T>
using Member = T RunConfig::*;

constexpr std::string_view kLa = "basic stigmergy entropy proposed";
constexpr std::string_view kLaAndAbtahi = "basic stigmergy entropy proposed abtahi";
constexpr std::string_view kEntropy = "entropy proposed";
constexpr std::string_view kDummies = "stigmergy proposed";
constexpr std::string_view kQ = "nash-q nash-bargaining single-q";

Range AtLeast(double min) { return Range{.min = min}; }
Range Between(double min, double max, bool min_open = false) {
  return Range{.min = min, .max = max, .min_open = min_open};
}

std::string Quote(std::string_view text) { return "'" + std::string(text) + "'"; }

void CheckRange(const ConfigField& f, double value, std::string_view text) {
  if (!f.range.contains(value)) throw ParameterError(std::string(f.parameter), f.range.words() + ", got " + std::string(text));
}

ConfigField Int(std::string_view name, std::string_view parameter, std::string_view help, Member<int> m,
                Range range, std::string_view used_by = "") {
  ConfigField f{name, parameter, help, FieldKind::kInt, {}, range, used_by, {}, {}};
  f.get = [m](const RunConfig& c) { return std::to_string(c.*m); };
  f.set = [m, f](RunConfig& c, std::string_view text) {
    const std::optional<long long> v = ParseInteger(text);
    if (!v || *v < std::numeric_limits<int>::min() || *v > std::numeric_limits<int>::max()) {
      throw ParameterError(std::string(f.parameter), "must be an integer, got " + Quote(text));
    }
    CheckRange(f, static_cast<double>(*v), text);
    c.*m = static_cast<int>(*v);
  };
  return f;
}

ConfigField Double(std::string_view name, std::string_view parameter, std::string_view help, Member<double> m,
                   Range range, std::string_view used_by = "") {
  ConfigField f{name, parameter, help, FieldKind::kDouble, {}, range, used_by, {}, {}};
  f.get = [m](const RunConfig& c) { return ShortestText(c.*m); };
  f.set = [m, f](RunConfig& c, std::string_view text) {
    const std::optional<double> v = ParseDouble(text);
    if (!v || !std::isfinite(*v)) throw ParameterError(std::string(f.parameter), "must be a finite number, got " + Quote(text));
    CheckRange(f, *v, text);
    c.*m = *v;
  };
  return f;
}

ConfigField Text(std::string_view name, std::string_view parameter, std::string_view help, Member<std::string> m,
                 std::vector<std::string_view> choices = {}, std::string_view used_by = "") {
  ConfigField f{name, parameter, help, choices.empty() ? FieldKind::kText : FieldKind::kChoice,
                std::move(choices), {}, used_by, {}, {}};
  f.get = [m](const RunConfig& c) { return c.*m; };
  f.set = [m, f](RunConfig& c, std::string_view text) {
    if (f.kind == FieldKind::kChoice) {
      bool known = false;
      for (std::string_view choice : f.choices) known = known || choice == text;
      if (!known) throw ParameterError(std::string(f.parameter), "must be one of " + [&] {
        std::string names;
        for (std::string_view choice : f.choices) names += (names.empty() ? "" : ", ") + std::string(choice);
        return names;
      }() + "; got " + Quote(text));
    }
    c.*m = std::string(text);
  };
  return f;
}

template <class E>
ConfigField Choice(std::string_view name, std::string_view parameter, std::string_view help, Member<E> m,
                   std::vector<std::string_view> choices, std::string_view used_by = "") {
  ConfigField f{name, parameter, help, FieldKind::kChoice, std::move(choices), {}, used_by, {}, {}};
  f.get = [m, f](const RunConfig& c) { return std::string(f.choices.at(static_cast<std::size_t>(c.*m))); };
  f.set = [m, f](RunConfig& c, std::string_view text) {
    std::string names;
    for (std::size_t i = 0; i < f.choices.size(); ++i) {
      if (f.choices[i] == text) {
        c.*m = static_cast<E>(i);
        return;
      }
      names += (names.empty() ? "" : ", ") + std::string(f.choices[i]);
    }
    throw ParameterError(std::string(f.parameter), "must be one of " + names + "; got " + Quote(text));
  };
  return f;
}

ConfigField Switch(std::string_view name, std::string_view parameter, std::string_view help, Member<bool> m,
                   std::string_view used_by = "") {
  ConfigField f{name, parameter, help, FieldKind::kSwitch, {}, {}, used_by, {}, {}};
  f.get = [m](const RunConfig& c) { return std::string(c.*m ? "true" : "false"); };
  f.set = [m, f](RunConfig& c, std::string_view text) {
    if (text != "true" && text != "false") {
      throw ParameterError(std::string(f.parameter), "must be true or false, got " + Quote(text));
    }
    c.*m = text == "true";
  };
  return f;
}

// dummy_states: a count, or "max" (-1) for m - 1; the game-dependent upper
// bound is checked by ResolveDummyStates.
ConfigField Dummies() {
  ConfigField f = Int("dummies", "dummy_states", "dummy states: a count in 0..m-1 or 'max'", &RunConfig::dummy_states,
                      AtLeast(0), kDummies);
  const auto count = f.set;
  f.get = [](const RunConfig& c) { return c.dummy_states == -1 ? std::string("max") : std::to_string(c.dummy_states); };
  f.set = [count, f](RunConfig& c, std::string_view text) {
    if (text == "max") {
      c.dummy_states = -1;
      return;
    }
    try {
      count(c, text);
    } catch (const ParameterError&) {
      throw ParameterError(std::string(f.parameter), "must be a count in 0..m-1 or 'max', got " + Quote(text));
    }
  };
  return f;
}

std::vector<ConfigField> MakeFields() {
  return {
      Text("algorithm", "algorithm", "basic|stigmergy|entropy|proposed or a baseline", &RunConfig::algorithm),
      Int("episodes", "episodes", "episodes per run", &RunConfig::episodes, AtLeast(1)),
      Int("max-steps", "max_steps", "steps per episode at most", &RunConfig::max_steps, AtLeast(1)),
      Double("a", "a", "reward parameter of the S-model scheme, (0, 1]", &RunConfig::a, Between(0, 1, true),
             kLaAndAbtahi),
      Double("b", "b", "penalty parameter, [0, 1] (0: L_R-I)", &RunConfig::b, Between(0, 1), kLaAndAbtahi),
      Double("K", "K", "entropy exponent of Eq. (13), >= 0", &RunConfig::K, AtLeast(0), kEntropy),
      Double("K-growth", "K_growth", "added to K after every episode (Experiment 9)", &RunConfig::K_growth, Range{},
             kEntropy),
      Dummies(),
      Choice("dummy-mode", "dummy_mode", "anchored|walking", &RunConfig::dummy_mode, {"anchored", "walking"}, kDummies),
      Choice("reward-normalization", "normalization", "immediate|cumulative", &RunConfig::normalization,
             {"immediate", "cumulative"}, kLa),
      Choice("start", "start", "fixed (the game's start state) | random", &RunConfig::start, {"fixed", "random"}),
      Double("alpha", "alpha", "Q-learning rate; <= 0 means 1/n(s,a)", &RunConfig::alpha, Range{}, kQ),
      Double("gamma", "gamma", "Q-learning discount", &RunConfig::gamma, Between(0, 1), kQ),
      Double("q-epsilon", "epsilon", "epsilon-greedy exploration; < 0 means 1/(1+n(s))", &RunConfig::epsilon, Range{},
             kQ),
      Switch("explore-uniform", "explore_uniform", "baselines act uniformly at random (offline)",
             &RunConfig::explore_uniform, kQ),
      Text("nash-selection", "nash_selection", "first|second|best-expected", &RunConfig::nash_selection,
           {"first", "second", "best-expected"}, "nash-q"),
      Double("disagreement", "disagreement", "Nash bargaining disagreement point", &RunConfig::disagreement, Range{},
             "nash-bargaining"),
  };
}

std::string Bound(double v) { return ShortestText(v); }

}  // namespace

bool Range::contains(double v) const {
  const bool above = min_open ? v > min : v >= min;
  const bool below = max_open ? v < max : v <= max;
  return above && below;
}

std::string Range::words() const {
  const bool has_min = std::isfinite(min);
  const bool has_max = std::isfinite(max);
  if (has_min && has_max) {
    return "must be in " + std::string(min_open ? "(" : "[") + Bound(min) + ", " + Bound(max) + (max_open ? ")" : "]");
  }
  if (has_min) return std::string("must be ") + (min_open ? "> " : ">= ") + Bound(min);
  if (has_max) return std::string("must be ") + (max_open ? "< " : "<= ") + Bound(max);
  return "";
}

bool ConfigField::used_by_algorithm(std::string_view algorithm) const {
  if (used_by.empty()) return true;
  std::istringstream words{std::string(used_by)};
  for (std::string word; words >> word;) {
    if (word == algorithm) return true;
  }
  return false;
}

const std::vector<ConfigField>& ConfigFields() {
  static const std::vector<ConfigField> fields = MakeFields();
  return fields;
}

const ConfigField* FindConfigField(std::string_view name) {
  for (const ConfigField& f : ConfigFields()) {
    if (f.name == name) return &f;
  }
  return nullptr;
}

const ConfigField* FieldOfParameter(std::string_view parameter) {
  for (const ConfigField& f : ConfigFields()) {
    if (f.parameter == parameter) return &f;
  }
  return nullptr;
}

ConfigParameters ToParameters(const RunConfig& config) {
  ConfigParameters out;
  for (const ConfigField& f : ConfigFields()) out.emplace_back(std::string(f.name), f.get(config));
  return out;
}

RunConfig FromParameters(const ConfigParameters& parameters, const std::string& context) {
  RunConfig config;
  std::vector<bool> seen(ConfigFields().size(), false);
  for (const auto& [name, text] : parameters) {
    const ConfigField* f = FindConfigField(name);
    if (f == nullptr) throw UsageError(context + ": unknown parameter " + Quote(name));
    const auto index = static_cast<std::size_t>(f - ConfigFields().data());
    if (seen[index]) throw UsageError(context + ": parameter " + Quote(name) + " appears twice");
    seen[index] = true;
    try {
      f->set(config, text);
    } catch (const ParameterError& e) {
      throw UsageError(context + ": parameter " + Quote(name) + " " + e.problem());
    }
  }
  for (std::size_t i = 0; i < seen.size(); ++i) {
    if (!seen[i]) throw UsageError(context + ": missing parameter " + Quote(ConfigFields()[i].name));
  }
  return config;
}

std::string FirstDifference(const RunConfig& x, const RunConfig& y) {
  for (const ConfigField& f : ConfigFields()) {
    if (f.get(x) != f.get(y)) return std::string(f.name);
  }
  return "";
}

std::string FlagMessage(const std::exception& error) {
  if (const auto* p = dynamic_cast<const ParameterError*>(&error)) {
    if (const ConfigField* f = FieldOfParameter(p->parameter())) return "--" + std::string(f->name) + " " + p->problem();
  }
  return error.what();
}

}  // namespace lamas
