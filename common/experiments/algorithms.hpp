// File: algorithms.hpp
// Every algorithm `lamas train --algorithm` accepts: the four learning-automata
// algorithms and the baselines, in one explicit registry.
#pragma once

#include "common/algorithms/learner.hpp"

namespace lamas {

const AlgorithmRegistry& AllAlgorithms();

// The factory for `name`; throws UsageError listing the valid names.
const AlgorithmEntry& FindAlgorithm(const std::string& name);

}  // namespace lamas
