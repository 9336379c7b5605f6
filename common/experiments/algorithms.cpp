#include "common/experiments/algorithms.hpp"

#include "common/algorithms/la_algorithms.hpp"
#include "common/baselines/baseline_registry.hpp"
#include "common/core/error.hpp"

namespace lamas {

const AlgorithmRegistry& AllAlgorithms() {
  static const AlgorithmRegistry registry = [] {
    AlgorithmRegistry r;
    RegisterLaAlgorithms(r);
    RegisterBaselines(r);
    return r;
  }();
  return registry;
}

const AlgorithmEntry& FindAlgorithm(const std::string& name) {
  if (const AlgorithmEntry* entry = AllAlgorithms().find(name)) return *entry;
  std::string names;
  for (const AlgorithmEntry& e : AllAlgorithms().entries()) names += (names.empty() ? "" : ", ") + e.name;
  throw UsageError("unknown --algorithm '" + name + "': expected one of " + names);
}

}  // namespace lamas
