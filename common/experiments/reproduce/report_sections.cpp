#include "common/experiments/reproduce/report_sections.hpp"

#include <algorithm>

#include "common/eval/nash_path.hpp"
#include "common/experiments/reproduce/claims.hpp"
#include "common/experiments/reproduce/presentation.hpp"

namespace lamas {
namespace {

std::string Pct(int k, std::size_t n) { return Fixed(100.0 * k / static_cast<double>(n), 0) + "%"; }

std::string PublishedText(double value) { return value < 0 ? "-" : Fixed(value, 0) + "%"; }

// Where a published percentage sits against our Wilson interval.
std::string Against(const char* who, double published, const MeanCi& ours) {
  if (published < 0) return "";
  const bool inside = published >= 100 * ours.lo - 1e-9 && published <= 100 * ours.hi + 1e-9;
  return std::string(who) + "'s " + Fixed(published, 0) + "% is " + (inside ? "inside" : "outside") +
         " our interval";
}

const char* const kTablesDiscussion =
    "**Why the columns differ.** The two publications disagree with each other (see "
    "`reference/grid-games-and-baselines.md`, the warning box under Tables 11-12): the seed paper "
    "quotes GG1 50/72/100 and GG2 24/45/100, Hu & Wellman 2003 report GG1 20/60/100 and GG2 50/54/68 "
    "(first equilibrium; 90 with the second) over 50 trials, and the seed paper's Single-Single values "
    "look swapped between the games. The source of the seed paper's baseline numbers could not be "
    "found, so neither column is a ground truth for ours. Ours follow Hu & Wellman's offline protocol "
    "(Q tables at 0, learning rate 1/n(s, a1, a2), uniform random actions, random distinct starts, "
    "gamma = 0.99) with the seed paper's 100 trials of 5000 episodes. Two protocol details move the "
    "Nash-Q rows: which equilibrium is \"first\" depends on the solver's enumeration order (ours: "
    "Lemke-Howson from labels 0, 1, ..., then support enumeration; Hu & Wellman: their Lemke-Howson "
    "code), and GG2's stage games have three equilibria, so the rule decides which one both agents "
    "converge to. Single-Q learners with uniform exploration learn values against a uniformly random "
    "partner, so whether they land on a Nash path is a matter of tie structure rather than learning, "
    "which is why Single-Q rows vary most between publications.\n\n";

void TableBlock(std::ostringstream& md, const TableData& t, const Results& results) {
  md << "### Table " << t.table->number << " (" << GameLabel(t.table->game) << ")\n\n"
     << "| agent 1 / agent 2 | seed paper | Hu & Wellman 2003 (Tables 11-12) | ours, L_R-I [95% Wilson] | "
        "ours, L_R-eP (beyond the paper) |\n|---|---|---|---|---|\n";
  std::string notes;
  for (const TableRowData& r : t.rows) {
    const CurveResult& c = results.curve(r.key);
    const int n = static_cast<int>(c.runs.size());
    const MeanCi w = WilsonInterval(c.nash_paths(), n);
    md << "| " << r.row->label << (r.row->extra ? " *(extra row)*" : "") << " | " << PublishedText(r.row->paper)
       << " | " << PublishedText(r.row->hw) << (r.row->hw_note.empty() ? "" : " (" + r.row->hw_note + ")") << " | "
       << Pct(c.nash_paths(), n) << " (" << c.nash_paths() << "/" << n << ") [" << Fixed(100 * w.lo, 0) << ", "
       << Fixed(100 * w.hi, 0) << "] | ";
    if (!r.lrep_key.empty()) {
      const CurveResult& l = results.curve(r.lrep_key);
      md << Pct(l.nash_paths(), static_cast<int>(l.runs.size()));
    } else {
      md << "-";
    }
    md << " |\n";
    std::string a = Against("the seed paper", r.row->paper, w), b = Against("Hu & Wellman", r.row->hw, w);
    if (!a.empty() || !b.empty()) {
      notes += "* " + r.row->label + ": ours " + Pct(c.nash_paths(), n) + "; " + a +
               (a.empty() || b.empty() ? "" : ", ") + b + ".\n";
    }
  }
  md << "\n" << notes << "\n";
}

// The run whose episodes-to-Nash is the median of the runs that got there.
const RunRecord& TypicalRun(const CurveResult& c) {
  std::vector<const RunRecord*> reached;
  for (const RunRecord& r : c.runs) {
    if (r.episodes_to_nash >= 0) reached.push_back(&r);
  }
  if (reached.empty()) return c.runs.front();
  std::sort(reached.begin(), reached.end(),
            [](const RunRecord* a, const RunRecord* b) { return a->episodes_to_nash < b->episodes_to_nash; });
  return *reached[reached.size() / 2];
}

// The paper-configuration proposed curve of `game` (Experiment 1, 7, 8 or 10).
const PlottedSeries* PaperProposed(const Results& results, const std::string& game) {
  const std::string key = SpecKey(game, LearnerSpec{"proposed", "", PaperProposedConfig(results.scale)});
  for (const FigureData& f : results.figures) {
    for (const PlottedSeries& s : f.series) {
      if (s.key == key) return &s;
    }
  }
  return nullptr;
}

std::string LockText(const CurveResult& c) {
  int cycles = 0;
  for (const RunRecord& r : c.runs) cycles += r.cycles ? 1 : 0;
  return std::to_string(c.locked_runs()) + "/" + std::to_string(c.runs.size()) + " locked (" +
         std::to_string(cycles) + " cycling)";
}

std::string SpeedText(const CurveResult& c) {
  const Speed s = SpeedOf(c);
  if (s.reached == 0) return "never";
  return Fixed(s.median, 0) + " [" + Fixed(s.p10, 0) + ", " + Fixed(s.p90, 0) + "], " +
         std::to_string(s.runs - s.reached) + " never";
}

void LrepTable(std::ostringstream& md, const FigureData& lri, const FigureData& lrep, const Results& results) {
  md << "**" << GameLabel(lri.game->name()) << "**\n\n| algorithm | scheme | Nash path | lock-in | late reward | "
        "episodes to Nash: median [p10, p90] |\n|---|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < lri.series.size(); ++i) {
    for (const auto& [name, figure] : {std::pair<const char*, const FigureData*>{"L_R-I", &lri}, {"L_R-eP", &lrep}}) {
      const CurveResult& c = results.curve(figure->series[i].key);
      md << "| " << lri.series[i].series.label << " | " << name << " | " << Pct(c.nash_paths(), c.runs.size()) << " | "
         << LockText(c) << " | " << Fixed(MeanWithCi(c.late_rewards()).mean) << " | " << SpeedText(c) << " |\n";
    }
  }
  md << "\n";
  const std::size_t proposed = lri.series.size() - 1;  // the ablation ends with the proposed algorithm
  const CurveResult& a = results.curve(lri.series[proposed].key);
  const CurveResult& b = results.curve(lrep.series[proposed].key);
  const Speed sa = SpeedOf(a), sb = SpeedOf(b);
  md << "**What the penalty buys and costs (proposed, " << GameLabel(lri.game->name()) << "):** Nash path "
     << Pct(a.nash_paths(), a.runs.size()) << " -> " << Pct(b.nash_paths(), b.runs.size()) << ", locked runs "
     << a.locked_runs() << " -> " << b.locked_runs();
  if (sa.reached > 0 && sb.reached > 0) {
    md << "; median episodes to Nash " << Fixed(sa.median, 0) << " -> " << Fixed(sb.median, 0) << " ("
       << (sb.median >= sa.median ? "+" : "") << Fixed(100.0 * (sb.median - sa.median) / sa.median, 0)
       << "%, p90 " << Fixed(sa.p90, 0) << " -> " << Fixed(sb.p90, 0) << ")";
  }
  md << ".\n\n";
}

// "agent 1: Up Up Right Right Right ..." -> "agent 1: Up Up Right (x98)": a locked
// rollout repeats its loop until the step cap, which would fill a screen.
std::string CollapseRepeats(const std::string& board) {
  std::istringstream lines(board);
  std::string out, line;
  while (std::getline(lines, line)) {
    const std::size_t colon = line.find(": ");
    if (line.rfind("agent ", 0) != 0 || colon == std::string::npos) {
      out += line + "\n";
      continue;
    }
    std::istringstream words(line.substr(colon + 2));
    std::vector<std::string> moves;
    for (std::string w; words >> w;) moves.push_back(w);
    out += line.substr(0, colon + 1);
    for (std::size_t i = 0; i < moves.size();) {
      std::size_t j = i;
      while (j < moves.size() && moves[j] == moves[i]) ++j;
      out += " " + moves[i];
      if (j - i > 3) out += " (x" + std::to_string(j - i) + ")";
      else for (std::size_t k = i + 1; k < j; ++k) out += " " + moves[k];
      i = j;
    }
    out += "\n";
  }
  return out;
}

void LockedExample(std::ostringstream& md, const MarkovGame& game, const CurveResult& c) {
  for (const RunRecord& r : c.runs) {
    if (!r.locked) continue;
    md << "One locked run of the proposed algorithm on " << GameLabel(game.name()) << " (L_R-I); the loop:";
    for (StateId s : r.cycle) md << " " << game.state_name(s);
    md << " (every automaton on it plays its greedy action with probability > 0.99):\n\n```\n"
       << CollapseRepeats(RenderPolicy(game, r.final_policy)) << "```\n\n";
    return;
  }
}

}  // namespace

void TablesSection(std::ostringstream& md, const Results& results) {
  if (results.tables.empty()) return;
  md << "## Tables 1-2 (section 7.2.3): offline learning, percentage of trials that reach a Nash path\n\n"
     << "**Paper:** \"when the both agent employ Nash-Q algorithm or both agent employ the proposed algorithm "
        "a Nash path is reached 100 percent of the time\".\n\n"
     << "Protocol: " << results.scale.offline_trials << " trials of " << results.scale.offline_episodes
     << " episodes, random distinct start positions; Q learners explore uniformly with learning rate 1/n; the "
        "proposed algorithm learns with its own action selection (a = 0.05, K = 1, maximum dummies); then "
        "the learned joint policy is tested from (0 2).\n\n";
  for (const TableData& t : results.tables) TableBlock(md, t, results);
  md << kTablesDiscussion;
}

void SpeedSection(std::ostringstream& md, const Results& results) {
  const std::vector<SpeedRow> rows = SpeedRows(results);
  if (rows.empty()) return;
  md << "## Speed of reaching the optimal policy\n\nEpisodes until the greedy policy first follows a Nash "
        "path and keeps it to the end of the run; median and 10th/90th percentiles over the runs that got "
        "there, and how many never did (within " << results.scale.online_episodes << " episodes).\n\n"
     << "| game | curve | runs | reached | never | median | p10 | p90 |\n|---|---|---|---|---|---|---|---|\n";
  for (const SpeedRow& r : rows) {
    md << "| " << GameLabel(r.game) << " | " << r.label << " | " << r.speed.runs << " | " << r.speed.reached << " | "
       << r.speed.runs - r.speed.reached << " | ";
    if (r.speed.reached > 0) md << Fixed(r.speed.median, 0) << " | " << Fixed(r.speed.p10, 0) << " | " << Fixed(r.speed.p90, 0);
    else md << "- | - | -";
    md << " |\n";
  }
  md << "\n";
}

void PolicySection(std::ostringstream& md, const Results& results) {
  bool any = false;
  for (const char* game : {"gg1", "gg2"}) {
    const PlottedSeries* s = PaperProposed(results, game);
    if (s == nullptr) continue;
    if (!any) md << "## Learned joint policy of a typical run\n\n";
    any = true;
    const CurveResult& c = results.curve(s->key);
    const RunRecord& r = TypicalRun(c);
    const GamePtr g = GameByName(game);
    md << "Proposed algorithm, paper configuration, " << GameLabel(game) << ": the run with the median episodes to "
       << "Nash (" << r.episodes_to_nash << "). Digits are the agents' cells in step order, letters their goals, "
       << "`^` a barrier.\n\n```\n" << RenderPolicy(*g, r.final_policy) << "```\n\n";
  }
}

void BeyondSection(std::ostringstream& md, const Results& results) {
  if (results.lrep_ablation.empty() && results.tables.empty()) return;
  md << "## Beyond the paper: L_R-I lock-in and L_R-eP\n\n"
     << "With L_R-I (b = 0) a penalty never moves an automaton, and Eq. (13) gives a small beta (a reward) "
        "to a move into a state whose automaton is already certain. A run can therefore settle on a loop "
        "that nothing can undo: we call a run **locked** when its greedy rollout from (0 2) revisits a "
        "state before any agent reaches its goal and every automaton on that loop plays its greedy action "
        "with probability > 0.99 (**cycling**: the rollout loops, whatever the probabilities). The extra "
        "column reruns the same runs with L_R-eP, b = a/10; the paper's setting stays the default "
        "everywhere else in this report.\n\n";
  const PlottedSeries* proposed = PaperProposed(results, "gg1");
  if (proposed != nullptr) {
    const CurveResult& c = results.curve(proposed->key);
    md << "**How often (proposed, paper configuration, GG1, online):** " << LockText(c) << " of "
       << c.runs.size() << " runs, " << Pct(c.locked_runs(), c.runs.size()) << ".\n\n";
    LockedExample(md, *GameByName("gg1"), c);
  }
  for (std::size_t i = 0; i < results.lrep_ablation.size(); ++i) {
    for (const FigureData& f : results.figures) {
      if (f.experiment->number == 1 && f.game->name() == results.lrep_ablation[i].game->name()) {
        LrepTable(md, f, results.lrep_ablation[i], results);
      }
    }
  }
  for (const TableData& t : results.tables) {
    for (const TableRowData& r : t.rows) {
      if (r.lrep_key.empty()) continue;
      const CurveResult& a = results.curve(r.key);
      const CurveResult& b = results.curve(r.lrep_key);
      md << "* Table " << t.table->number << ", proposed offline: L_R-I " << Pct(a.nash_paths(), a.runs.size())
         << " Nash paths, " << LockText(a) << "; L_R-eP " << Pct(b.nash_paths(), b.runs.size()) << ", "
         << LockText(b) << ".\n";
    }
  }
  md << "\n";
}

}  // namespace lamas
