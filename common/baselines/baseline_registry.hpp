// File: baseline_registry.hpp
// Adds the comparison algorithms of the seed paper (section 7.2.2 Experiment 10,
// section 7.2.3) to an AlgorithmRegistry:
//   nash-q           Hu & Wellman 2003, both agents, selection config.nash_selection
//   nash-bargaining  Qiao et al. 2006, disagreement point config.disagreement
//   single-q         independent single-agent Q-learning for every agent
//   abtahi           Abtahi & Meybodi 2008 (seed paper Fig. 1), scheme (a, b)
// Mixed pairs (Tables 1-2) are built with MakePairedLearner (paired_learner.hpp).
//
// Example:
//   AlgorithmRegistry registry;
//   RegisterBaselines(registry);
//   auto learner = registry.find("nash-q")->make(MakeGG1(), config, /*seed=*/1, /*run=*/0);
#pragma once

#include "common/algorithms/learner.hpp"

namespace lamas {

void RegisterBaselines(AlgorithmRegistry& registry);

}  // namespace lamas
