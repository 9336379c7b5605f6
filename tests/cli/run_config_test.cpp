// RunConfig's field table is its one declaration: every field, set to a value
// that is not its default, comes back unchanged through the flags, the wire
// (GameSpec), the store's checkpoint and summary.json; names the table does
// not know, or misses, are refused by name.
#include <gtest/gtest.h>

#include <map>

#include "common/algorithms/dummy_agents.hpp"
#include "common/algorithms/run_config.hpp"
#include "common/core/error.hpp"
#include "common/experiments/train_outputs.hpp"
#include "common/games/registry.hpp"
#include "common/protocol/run_spec.hpp"
#include "services/lamas/run_flags.hpp"

namespace lamas {
namespace {

// A value other than the default for every field; a new field without one
// fails EveryFieldHasATestValue.
const std::map<std::string, std::string> kOther = {
    {"algorithm", "nash-q"}, {"episodes", "7"},        {"max-steps", "9"},
    {"a", "0.3"},            {"b", "0.1"},             {"K", "2.5"},
    {"K-growth", "0.125"},   {"dummies", "3"},         {"dummy-mode", "walking"},
    {"reward-normalization", "cumulative"},            {"start", "random"},
    {"alpha", "0.2"},        {"gamma", "0.5"},         {"q-epsilon", "0.05"},
    {"explore-uniform", "true"},                       {"nash-selection", "second"},
    {"disagreement", "-1.5"}};

RunConfig OtherConfig() {
  RunConfig c;
  for (const auto& [name, text] : kOther) FindConfigField(name)->set(c, text);
  return c;
}

TEST(RunConfigFields, EveryFieldHasATestValueThatIsNotItsDefault) {
  const RunConfig defaults;
  for (const ConfigField& f : ConfigFields()) {
    const auto it = kOther.find(std::string(f.name));
    ASSERT_NE(it, kOther.end()) << f.name;
    EXPECT_NE(it->second, f.get(defaults)) << f.name;
  }
  EXPECT_EQ(kOther.size(), ConfigFields().size());
}

TEST(RunConfigFields, EveryFieldRoundTripsThroughTheFlags) {
  for (const ConfigField& f : ConfigFields()) {
    CLI::App app;
    RunFlags flags;
    AddRunFlags(app, flags, /*with_runs=*/true);
    std::vector<std::string> args = {"--" + std::string(f.name)};
    if (f.kind != FieldKind::kSwitch) args.push_back(kOther.at(std::string(f.name)));
    std::reverse(args.begin(), args.end());  // CLI11 takes them last first
    app.parse(args);
    const RunConfig config = ToRunConfig(flags, *LoadGame("gg1"));
    EXPECT_EQ(f.get(config), kOther.at(std::string(f.name))) << f.name;
    RunConfig expected;  // that field set, every other one its default
    f.set(expected, kOther.at(std::string(f.name)));
    expected.dummy_states = ResolveDummyStates(*LoadGame("gg1"), expected.dummy_states);  // 'max' is resolved
    EXPECT_EQ(FirstDifference(config, expected), "") << f.name;
  }
}

TEST(RunConfigFields, EveryFieldRoundTripsThroughTheGameSpec) {
  // MakeRunSpec runs the learning-automata algorithms only; the parameters
  // themselves go through the sample whatever they are.
  RunConfig la;
  la.algorithm = "proposed";
  const protocol::RunSpec spec = protocol::MakeRunSpec(LoadGame("gg1"), la, 5, protocol::RunMode::kLockstep, 11);
  wire::GameSpec sample = protocol::ToGameSpec(spec);
  EXPECT_EQ(FirstDifference(protocol::FromGameSpec(sample, "").config, la), "");
  const RunConfig other = OtherConfig();
  sample.parameters().clear();
  for (const auto& [name, value] : ToParameters(other)) {
    wire::RunParameter p;
    p.name(name);
    p.value(value);
    sample.parameters().push_back(p);
  }
  const RunConfig back = protocol::ConfigOfGameSpec(sample);
  for (const ConfigField& f : ConfigFields()) EXPECT_EQ(f.get(back), kOther.at(std::string(f.name))) << f.name;
}

TEST(RunConfigFields, DoublesTravelAsTheirShortestExactText) {
  RunConfig c;
  c.a = 0.1 + 0.2;  // 0.30000000000000004
  c.K = 1.0 / 3.0;
  const RunConfig back = FromParameters(ToParameters(c), "test");
  EXPECT_EQ(back.a, c.a);
  EXPECT_EQ(back.K, c.K);
  EXPECT_EQ(FindConfigField("a")->get(RunConfig{}), "0.05");
}

TEST(RunConfigFields, AnUnknownOrMissingParameterIsRefusedByName) {
  ConfigParameters p = ToParameters(RunConfig{});
  p.emplace_back("speed", "11");
  try {
    FromParameters(p, "GameSpec");
    FAIL();
  } catch (const UsageError& e) {
    EXPECT_STREQ(e.what(), "GameSpec: unknown parameter 'speed'");
  }
  p.pop_back();
  p.erase(p.begin() + 2);  // max-steps
  try {
    FromParameters(p, "GameSpec");
    FAIL();
  } catch (const UsageError& e) {
    EXPECT_STREQ(e.what(), "GameSpec: missing parameter 'max-steps'");
  }
}

TEST(RunConfigFields, EveryFieldRoundTripsThroughTheCheckpoint) {
  const RunConfig other = OtherConfig();
  proto::StoreCheckpoint written;
  protocol::WriteRunConfig(other, written);
  proto::StoreCheckpoint read;
  ASSERT_TRUE(read.ParseFromString(written.SerializeAsString()));
  EXPECT_EQ(protocol::RefuseRunConfig(read, other), "");
  for (const ConfigField& f : ConfigFields()) {
    RunConfig differs = other;
    f.set(differs, f.get(RunConfig{}));
    EXPECT_EQ(protocol::RefuseRunConfig(read, differs),
              "it holds another run configuration: --" + std::string(f.name) + " " + kOther.at(std::string(f.name)) +
                  ", not " + f.get(RunConfig{}));
  }
}

TEST(RunConfigFields, EveryFieldIsInTheSummaryConfigObjectAsGiven) {
  const std::string json = ConfigJson(OtherConfig());
  for (const ConfigField& f : ConfigFields()) {
    const std::string& text = kOther.at(std::string(f.name));
    const bool quoted = f.kind == FieldKind::kText || f.kind == FieldKind::kChoice;
    const std::string entry = "\"" + std::string(f.name) + "\":" + (quoted ? "\"" + text + "\"" : text);
    EXPECT_NE(json.find(entry), std::string::npos) << entry << " in " << json;
  }
}

TEST(RunConfigFields, RangesAreWrittenInWords) {
  EXPECT_EQ(FindConfigField("episodes")->range.words(), "must be >= 1");
  EXPECT_EQ(FindConfigField("a")->range.words(), "must be in (0, 1]");
  EXPECT_EQ(FindConfigField("alpha")->range.words(), "");
  RunConfig c;
  try {
    FindConfigField("max-steps")->set(c, "0");
    FAIL();
  } catch (const ParameterError& e) {
    EXPECT_EQ(FlagMessage(e), "--max-steps must be >= 1, got 0");
  }
  EXPECT_EQ(FlagMessage(ParameterError("a", "must be in (0, 1], got 0")), "--a must be in (0, 1], got 0");
  EXPECT_EQ(FlagMessage(ParameterError("no_such", "is odd")), "no_such is odd");
}

}  // namespace
}  // namespace lamas
