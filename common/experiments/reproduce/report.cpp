#include "common/experiments/reproduce/report.hpp"

#include <algorithm>
#include <sstream>

#include "common/eval/nash_path.hpp"
#include "common/experiments/reproduce/claims.hpp"
#include "common/experiments/reproduce/presentation.hpp"
#include "common/experiments/reproduce/report_sections.hpp"

namespace lamas {
namespace {

void Header(std::ostringstream& md, const Results& r) {
  const Scale& s = r.scale;
  const double utilisation = r.wall_seconds > 0 ? r.cpu_seconds / (r.wall_seconds * r.threads) : 0.0;
  md << "# Reproduction of the seed paper's section 7\n\n"
     << "Masoumi & Meybodi, *Speeding up learning automata based multi agent systems using the concepts "
        "of stigmergy and entropy*, section 7, rerun by `lamas reproduce` at **" << s.name << " scale**: "
     << s.online_runs << " runs of " << s.online_episodes << " episodes per online curve, "
     << s.offline_trials << " offline trials of " << s.offline_episodes << " episodes per table row; seed "
     << r.seed << ".\n\n"
     << "**Timing:** " << Fixed(r.wall_seconds) << " s wall on " << r.threads << " threads, " << Fixed(r.cpu_seconds)
     << " s CPU in this process (" << Fixed(100 * utilisation, 0) << "% of the threads' time); 1-minute load average "
     << Fixed(r.load_before, 2) << " before and " << Fixed(r.load_after, 2)
     << " after. A load above the thread count means other work competed for the cores and the wall time is "
        "longer than on an idle machine.\n\n";
}

void Method(std::ostringstream& md) {
  md << "## How to read this report\n\n"
     << "* Games: Hu & Wellman's GG1 and GG2 (3x3, legal moves only, both agents bounce back on a collision "
        "and get -1, the GG2 barrier applies to Up from cells 0 and 2 only); online runs start at (0 2).\n"
     << "* Settings the paper leaves open: 1000 episodes per online run, at most 100 steps per episode, "
        "immediate reward normalisation, anchored dummy agents (Fig. 3 as written), and the paper's best "
        "setting a = 0.05, b = 0 (L_R-I), K = 1, maximum dummies wherever an experiment does not vary it. "
        "Nash-Q and Nash bargaining online use epsilon-greedy with epsilon = 0.1.\n"
     << "* **late reward**: agent 1's reward per episode averaged over the last 20% of episodes of a run, "
        "then over runs, with a 95% confidence interval. **Nash path**: the run's final greedy policy "
        "(argmax of every automaton) follows a Nash path from (0 2) by Hu & Wellman's criterion. "
        "**Episodes to Nash**: the episode after which the greedy policy follows a Nash path and keeps doing "
        "so until the end of the run.\n"
     << "* **A beats B** when A is better on both metrics (late reward, Nash-path rate) by more than 1.96 "
        "standard errors: HOLDS; on one: PARTLY; on neither: DOES NOT HOLD. \"X is the best\" holds on a "
        "metric when X has the best mean or is statistically tied with it. An experiment HOLDS when all "
        "its checks hold, DOES NOT HOLD when none does, otherwise PARTLY.\n"
     << "* The figures plot the mean over runs with a shaded 95% confidence band; the CSVs hold the same "
        "numbers.\n\n";
}

void Overview(std::ostringstream& md, const Results& r) {
  if (r.figures.empty()) return;
  md << "## Verdicts at a glance\n\n| Exp. | Fig. | claim | GG1 | GG2 |\n|---|---|---|---|---|\n";
  for (std::size_t i = 0; i + 1 < r.figures.size(); i += 2) {
    const FigureData& g1 = r.figures[i];
    const FigureData& g2 = r.figures[i + 1];
    md << "| " << g1.experiment->number << " | " << FigureOf(*g1.experiment, "gg1")
       << (g1.experiment->number == 10 ? ", 18" : "") << " | " << g1.experiment->purpose << " | "
       << VerdictText(JudgeFigure(g1, r).verdict) << " | " << VerdictText(JudgeFigure(g2, r).verdict) << " |\n";
  }
  md << "\n";
}

void ExperimentSection(std::ostringstream& md, const Results& r, std::size_t first) {
  const Experiment& e = *r.figures[first].experiment;
  md << "## Experiment " << e.number << " (section " << e.section << "): " << e.purpose << "\n\n"
     << "**Paper:** " << e.claim << ".\n\n**Setup:** " << e.parameters << ".\n\n";
  for (std::size_t i = first; i < first + 2 && i < r.figures.size(); ++i) {
    const FigureData& f = r.figures[i];
    const Judgement j = JudgeFigure(f, r);
    md << "**" << GameLabel(f.game->name()) << ": " << VerdictText(j.verdict) << "**\n\n";
    for (const ClaimCheck& c : j.checks) {
      md << "* " << c.statement << ": **" << VerdictText(c.verdict) << "**. " << c.measured << ".\n";
    }
    md << "\n| curve | " << "late reward [95% CI] / Nash path / speed |\n|---|---|\n";
    for (const PlottedSeries& s : f.series) md << "| " << s.series.label << " | " << DescribeCurve(r.curve(s.key)) << " |\n";
    md << "\n![" << MakeFigureSpec(f, false).title << "](" << MakeFigureSpec(f, false).file << ")\n\n";
  }
}

}  // namespace

std::string ReportMarkdown(const Results& results, const std::string& figures_note) {
  std::ostringstream md;
  Header(md, results);
  if (!figures_note.empty()) md << "> **Figures missing:** " << figures_note << "\n\n";
  Method(md);
  Overview(md, results);
  for (std::size_t i = 0; i < results.figures.size(); i += 2) ExperimentSection(md, results, i);
  TablesSection(md, results);
  SpeedSection(md, results);
  PolicySection(md, results);
  BeyondSection(md, results);
  return md.str();
}

}  // namespace lamas
