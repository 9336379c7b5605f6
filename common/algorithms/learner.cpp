#include "common/algorithms/learner.hpp"

#include "common/core/error.hpp"

namespace lamas {

void AlgorithmRegistry::add(AlgorithmEntry entry) {
  LAMAS_CHECK(find(entry.name) == nullptr, "duplicate algorithm " + entry.name);
  entries_.push_back(std::move(entry));
}

const AlgorithmEntry* AlgorithmRegistry::find(const std::string& name) const {
  for (const AlgorithmEntry& e : entries_) {
    if (e.name == name) return &e;
  }
  return nullptr;
}

}  // namespace lamas
