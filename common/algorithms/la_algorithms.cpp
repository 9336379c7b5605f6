#include "common/algorithms/la_algorithms.hpp"

#include "common/algorithms/la_learner.hpp"

namespace lamas {
namespace {

void AddVariant(AlgorithmRegistry& registry, const std::string& name, const std::string& summary) {
  const LaVariant variant = *LaVariantByName(name);
  registry.add({name, summary,
                [variant](GamePtr game, const RunConfig& config, std::uint64_t seed, int run) {
                  return std::make_unique<LaLearner>(std::move(game), config, variant, seed, run);
                }});
}

}  // namespace

void RegisterLaAlgorithms(AlgorithmRegistry& registry) {
  AddVariant(registry, "basic", "learning automata, immediate reward only (Fig. 6)");
  AddVariant(registry, "stigmergy", "basic + dummy agents (Algorithm 1, Fig. 7)");
  AddVariant(registry, "entropy", "basic + next-state entropy in the reinforcement (Algorithm 2)");
  AddVariant(registry, "proposed", "stigmergy and entropy together (Fig. 3)");
}

}  // namespace lamas
