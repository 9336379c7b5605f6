// File: la_algorithms.hpp
// Registers the four learning-automata algorithms (basic, stigmergy, entropy,
// proposed) in an AlgorithmRegistry.
#pragma once

#include "common/algorithms/learner.hpp"

namespace lamas {

void RegisterLaAlgorithms(AlgorithmRegistry& registry);

}  // namespace lamas
