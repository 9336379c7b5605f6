#include "common/baselines/baseline_registry.hpp"

#include "common/baselines/abtahi_learner.hpp"
#include "common/baselines/nash_bargaining_learner.hpp"
#include "common/baselines/nash_q_learner.hpp"
#include "common/baselines/single_q_learner.hpp"

namespace lamas {

void RegisterBaselines(AlgorithmRegistry& registry) {
  registry.add(
      {"nash-q", "Nash-Q (Hu & Wellman 2003), Lemke-Howson stage games", MakeNashQLearner});
  registry.add({"nash-bargaining", "Nash bargaining Q-learning (Qiao et al. 2006)",
                MakeNashBargainingLearner});
  registry.add({"single-q", "independent single-agent Q-learning", MakeSingleQLearner});
  registry.add({"abtahi", "Abtahi & Meybodi 2008 path-cost learning automata",
                [](GamePtr game, const RunConfig& config, std::uint64_t seed, int run) {
                  return std::unique_ptr<Learner>(
                      std::make_unique<AbtahiLearner>(std::move(game), config, seed, run));
                }});
}

}  // namespace lamas
