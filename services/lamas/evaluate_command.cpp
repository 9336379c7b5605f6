// `lamas evaluate`: judge a saved policy (design S10) on the game's exact model.
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "common/core/error.hpp"
#include "common/eval/evaluation.hpp"
#include "common/eval/nash_path.hpp"
#include "common/experiments/json_writer.hpp"
#include "common/experiments/policy_io.hpp"
#include "common/games/registry.hpp"
#include "services/lamas/commands.hpp"

namespace lamas {
namespace {

struct EvaluateOptions {
  std::string game = "gg1";
  std::string policy;
  double gamma = kEvaluationGamma;
  bool json = false;
};

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw UsageError("cannot read --policy " + path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void RunEvaluate(const EvaluateOptions& options) {
  const GamePtr game = LoadGame(options.game);
  const JointPolicy policy = PolicyFromTsv(*game, ReadFile(options.policy), options.policy);
  const PolicyJudgement judgement = JudgePolicy(*game, policy, game->start_state(), options.gamma);
  const bool nash_path = FollowsNashPath(*game, policy);
  if (options.json) {
    JsonWriter json;
    json.begin_object().field("game", game->name()).field("nash_path", nash_path);
    json.field("nashconv", judgement.nash_conv);
    json.begin_array("value");
    for (double v : judgement.value) json.value(v);
    json.end_array().begin_array("best_response");
    for (double v : judgement.best_response) json.value(v);
    json.end_array().end_object();
    std::cout << json.str() << std::endl;
    return;
  }
  std::cout << RenderPolicy(*game, policy) << "\n";
  for (int i = 0; i < game->num_agents(); ++i) {
    std::cout << "agent " << i + 1 << ": value " << judgement.value[i] << ", best response "
              << judgement.best_response[i] << "\n";
  }
  std::cout << "NashConv " << judgement.nash_conv << "; follows a Nash path: " << (nash_path ? "yes" : "no")
            << "\n";
}

}  // namespace

void AddEvaluateCommand(CLI::App& app) {
  auto options = std::make_shared<EvaluateOptions>();
  CLI::App* evaluate = app.add_subcommand("evaluate", "judge a saved policy (policy.tsv) on a game");
  evaluate->add_option("--game", options->game, "the game the policy was learned on")->capture_default_str();
  evaluate->add_option("--policy", options->policy, "policy.tsv written by lamas train")->required();
  evaluate->add_option("--gamma", options->gamma, "discount")->capture_default_str()->check(CLI::Range(0.0, 0.999999));
  evaluate->add_flag("--json", options->json, "print the judgement as JSON");
  evaluate->callback([options] { RunEvaluate(*options); });
}

}  // namespace lamas
