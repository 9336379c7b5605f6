// The outputs of the scaling study (scaling.hpp): CSVs, summary.json with the
// figure list for scripts/plot_results.py, the ladder's game files, report.md.
#include <algorithm>
#include <cstdio>
#include <functional>
#include <optional>

#include "common/core/error.hpp"
#include "common/experiments/json_writer.hpp"
#include "common/experiments/reproduce/outputs.hpp"
#include "common/experiments/reproduce/scaling.hpp"
#include "common/experiments/reproduce/stats.hpp"
#include "common/games/game_file.hpp"
#include "common/games/grid_game.hpp"

namespace lamas {
namespace {

const ScalingGame& GameOf(const ScalingResults& r, const ScalingCell& c) { return r.scale.games[c.game]; }
const ScalingVariant& VariantOf(const ScalingResults& r, const ScalingCell& c) { return r.scale.variants[c.variant]; }

bool IsLa(const ScalingCell& c) { return !c.runs.empty() && !c.runs.front().touched.empty(); }

std::vector<double> Column(const std::vector<ScalingRun>& runs, const std::function<std::optional<double>(const ScalingRun&)>& f) {
  std::vector<double> out;
  for (const ScalingRun& r : runs) {
    if (const std::optional<double> v = f(r)) out.push_back(*v);
  }
  return out;
}

std::optional<double> EpisodesToSolved(const ScalingRun& r) {
  return r.episodes_to_solved >= 0 ? std::optional<double>(r.episodes_to_solved) : std::nullopt;
}
std::optional<double> SecondsToSolved(const ScalingRun& r) {
  return r.episodes_to_solved >= 0 ? std::optional<double>(r.seconds_to_solved) : std::nullopt;
}
std::optional<double> EpisodesToPath(const ScalingRun& r) {
  return r.episodes_to_nash_path >= 0 ? std::optional<double>(r.episodes_to_nash_path) : std::nullopt;
}
std::optional<double> SecondsToPath(const ScalingRun& r) {
  return r.episodes_to_nash_path >= 0 ? std::optional<double>(r.seconds_to_nash_path) : std::nullopt;
}

// One per-checkpoint quantity of a run.
using Trace = std::function<const std::vector<double>&(const ScalingRun&)>;

MeanCi AtCheckpoint(const ScalingCell& c, const Trace& trace, std::size_t k) {
  std::vector<double> values;
  for (const ScalingRun& r : c.runs) values.push_back(trace(r).at(k));
  return MeanWithCi(values);
}

struct SeriesRef {
  std::string label, column;
};

struct FigureEntry {
  std::string file, csv, title, x, x_label, y_label;
  std::vector<SeriesRef> series;
  std::vector<std::pair<int, std::string>> ticks;
  double y_min = 0.0;
  std::optional<double> y_max;
  std::string data;  // the CSV text
};

std::string Header(const std::string& x, const std::vector<SeriesRef>& series) {
  std::string line = x;
  for (const SeriesRef& s : series) line += "," + s.column + " mean," + s.column + " lo," + s.column + " hi";
  return line + "\n";
}

// Per game: a per-checkpoint trace of every (LA-only when `la_only`) learner.
FigureEntry EpisodeFigure(const ScalingResults& r, int game, const std::string& what, const std::string& y_label,
                          const Trace& trace, bool la_only, std::optional<double> y_max) {
  const ScalingGame& g = r.scale.games[game];
  FigureEntry f{"scaling_" + g.name + "_" + what + ".png", "scaling_" + g.name + "_" + what + ".csv",
                y_label + " over the episodes, " + g.name + " (" + g.summary + "), " + std::to_string(r.scale.runs) +
                    " runs",
                "episode", "Episode", y_label, {}, {}, 0.0, y_max, ""};
  std::string& csv = f.data;
  std::vector<const ScalingCell*> cells;
  for (const ScalingCell& c : r.cells) {
    if (c.game != game || !c.skipped.empty() || (la_only && !IsLa(c))) continue;
    cells.push_back(&c);
    f.series.push_back({VariantOf(r, c).label, VariantOf(r, c).id});
  }
  csv = Header("episode", f.series);
  if (cells.empty()) return f;
  for (std::size_t k = 0; k < cells.front()->checkpoint_episodes.size(); ++k) {
    csv += std::to_string(cells.front()->checkpoint_episodes[k]);
    for (const ScalingCell* c : cells) {
      const MeanCi m = AtCheckpoint(*c, trace, k);
      // (appended piecewise: "," + std::string&& trips GCC 12's -Wrestrict)
      for (const double x : {m.mean, m.lo, m.hi}) csv.append(",").append(ShortNumber(x));
    }
    csv += "\n";
  }
  return f;
}

using CellStat = std::function<std::optional<MeanCi>(const ScalingCell&)>;

// One row per game of the ladder, one series per learner.
FigureEntry LadderFigure(const ScalingResults& r, const std::string& what, const std::string& title,
                         const std::string& y_label, const CellStat& stat, std::optional<double> y_max) {
  FigureEntry f{"scaling_ladder_" + what + ".png", "scaling_ladder_" + what + ".csv", title, "game", "Game (non-terminal states)",
                y_label, {}, {}, 0.0, y_max, ""};
  std::string& csv = f.data;
  std::vector<int> variants;
  for (std::size_t v = 0; v < r.scale.variants.size(); ++v) {
    bool any = false;
    for (const ScalingCell& c : r.cells) any = any || (c.variant == static_cast<int>(v) && c.skipped.empty() && stat(c));
    if (!any) continue;
    variants.push_back(static_cast<int>(v));
    f.series.push_back({r.scale.variants[v].label, r.scale.variants[v].id});
  }
  csv = Header("game", f.series);
  for (std::size_t g = 0; g < r.scale.games.size(); ++g) {
    csv += std::to_string(g);
    int states = 0;
    for (int v : variants) {
      std::optional<MeanCi> m;
      for (const ScalingCell& c : r.cells) {
        if (c.game == static_cast<int>(g) && c.variant == v && c.skipped.empty()) {
          m = stat(c);
          states = c.runs.front().states;
        }
      }
      if (!m) {
        csv += ",,,";
        continue;
      }
      for (const double x : {m->mean, m->lo, m->hi}) csv.append(",").append(ShortNumber(x));
    }
    csv += "\n";
    f.ticks.emplace_back(static_cast<int>(g), r.scale.games[g].name + "\n(" + std::to_string(states) + ")");
  }
  return f;
}

std::optional<MeanCi> SolvedRate(const ScalingCell& c) { return WilsonInterval(c.solved(), static_cast<int>(c.runs.size())); }

std::vector<FigureEntry> AllFigures(const ScalingResults& r) {
  std::vector<FigureEntry> figures;
  auto add = [&](FigureEntry f) { figures.push_back(std::move(f)); };
  for (std::size_t g = 0; g < r.scale.games.size(); ++g) {
    const int game = static_cast<int>(g);
    FigureEntry f = EpisodeFigure(r, game, "nashconv", "NashConv of the greedy policy",
                                  [](const ScalingRun& run) -> const std::vector<double>& { return run.nash_conv; },
                                  false, std::nullopt);
    add(std::move(f));
    f = EpisodeFigure(r, game, "certain", "Fraction of automata certain (p >= 0.99)",
                      [](const ScalingRun& run) -> const std::vector<double>& { return run.certain; }, true, 1.0);
    add(std::move(f));
  }
  const std::string runs = std::to_string(r.scale.runs) + " runs";
  add(LadderFigure(r, "solved", "Runs ending with NashConv <= 0.01, per game (" + runs + ", Wilson 95% CI)",
                   "Fraction of runs", SolvedRate, 1.0));
  add(LadderFigure(r, "nash_path", "Runs ending on a Nash path, grid games (" + runs + ", Wilson 95% CI)",
                   "Fraction of runs",
                   [&](const ScalingCell& c) -> std::optional<MeanCi> {
                     if (!GameOf(r, c).grid) return std::nullopt;
                     return WilsonInterval(c.nash_paths(), static_cast<int>(c.runs.size()));
                   },
                   1.0));
  add(LadderFigure(r, "locked", "Runs whose final greedy policy is locked in a cycle, grid games (" + runs + ")",
                   "Fraction of runs",
                   [&](const ScalingCell& c) -> std::optional<MeanCi> {
                     if (!GameOf(r, c).grid || !IsLa(c)) return std::nullopt;
                     return WilsonInterval(c.locked(), static_cast<int>(c.runs.size()));
                   },
                   1.0));
  add(LadderFigure(r, "touched_early",
                   "Dummy coverage: automata moved off uniform after the first checkpoint (1/" +
                       std::to_string(r.scale.checkpoints) + " of the episodes)",
                   "Fraction of automata",
                   [](const ScalingCell& c) -> std::optional<MeanCi> {
                     if (!IsLa(c)) return std::nullopt;
                     return AtCheckpoint(c, [](const ScalingRun& run) -> const std::vector<double>& { return run.touched; }, 1);
                   },
                   1.0));
  add(LadderFigure(r, "cpu_per_episode", "Learning CPU seconds per episode (one thread)", "CPU seconds per episode",
                   [&](const ScalingCell& c) -> std::optional<MeanCi> {
                     const double episodes = GameOf(r, c).episodes;
                     return MeanWithCi(Column(c.runs, [&](const ScalingRun& run) { return run.seconds / episodes; }));
                   },
                   std::nullopt));
  return figures;
}

void FigureJson(JsonWriter& json, const FigureEntry& f) {
  json.begin_object()
      .field("file", f.file)
      .field("csv", f.csv)
      .field("title", f.title)
      .field("x", f.x)
      .field("x_label", f.x_label)
      .field("y_label", f.y_label)
      .field("y2_label", "")
      .field("smooth", false)
      .field("y_min", f.y_min);
  if (f.y_max) json.field("y_max", *f.y_max);
  json.begin_array("x_ticks");
  for (const auto& [value, label] : f.ticks) json.begin_object().field("value", value).field("label", label).end_object();
  json.end_array().begin_array("series");
  for (const SeriesRef& s : f.series) {
    json.begin_object().field("label", s.label).field("column", s.column).field("axis", 0).end_object();
  }
  json.end_array().end_object();
}

std::string Median(const std::vector<double>& v, int decimals) { return v.empty() ? "-" : Fixed(Percentile(v, 0.5), decimals); }

// NashConv is >= 0: the normal interval's lower end is clipped there.
std::string Ci(const MeanCi& m, int decimals) {
  return Fixed(m.mean, decimals) + " [" + Fixed(std::max(0.0, m.lo), decimals) + ", " + Fixed(m.hi, decimals) + "]";
}

void CellJson(JsonWriter& json, const ScalingResults& r, const ScalingCell& c) {
  json.begin_object().field("game", GameOf(r, c).name).field("variant", VariantOf(r, c).id);
  if (!c.skipped.empty()) {
    json.field("skipped", c.skipped).end_object();
    return;
  }
  const MeanCi conv = MeanWithCi(Column(c.runs, [](const ScalingRun& run) { return run.final_nash_conv; }));
  json.field("runs", static_cast<int>(c.runs.size()))
      .field("states", c.runs.front().states)
      .field("solved", c.solved())
      .field("final_nash_conv_mean", conv.mean)
      .field("final_nash_conv_ci_low", conv.lo)
      .field("final_nash_conv_ci_high", conv.hi)
      .field("runs_reaching_solved", static_cast<int>(Column(c.runs, EpisodesToSolved).size()))
      .field("nash_paths", c.nash_paths())
      .field("locked", c.locked())
      .field("mean_run_cpu_seconds", MeanWithCi(Column(c.runs, [](const ScalingRun& run) { return run.seconds; })).mean);
  json.end_object();
}

}  // namespace

void WriteScalingOutputs(const std::string& dir, const ScalingResults& results) {
  const std::vector<FigureEntry> figures = AllFigures(results);
  for (const FigureEntry& f : figures) WriteTextFile(dir, f.csv, f.data);
  JsonWriter json;
  json.begin_object()
      .field("experiment", "scaling")
      .field("scale", results.scale.name)
      .field("seed", static_cast<std::int64_t>(results.seed))
      .field("threads", results.threads)
      .field("runs", results.scale.runs)
      .field("wall_seconds", results.wall_seconds)
      .field("cpu_seconds", results.cpu_seconds)
      .field("load_before", results.load_before)
      .field("load_after", results.load_after)
      .begin_array("cells");
  for (const ScalingCell& c : results.cells) CellJson(json, results, c);
  json.end_array().begin_array("figures");
  for (const FigureEntry& f : figures) FigureJson(json, f);
  json.end_array().end_object();
  WriteTextFile(dir, "summary.json", json.str());
  // The ladder as game files (`lamas train --game DIR/FILE`); the random family's run-0 game.
  for (const ScalingGame& g : results.scale.games) {
    const GamePtr game = g.make(results.seed, 0);
    if (const auto* grid = dynamic_cast<const GridGame*>(game.get())) {
      WriteTextFile(dir, g.name + ".grid", FormatGridLayout(grid->spec()));
    } else {
      WriteTextFile(dir, g.name + ".textproto", ToText(*game));
    }
  }
}

std::string ScalingReportMarkdown(const ScalingResults& r, const std::string& figures_note) {
  const ScalingScale& s = r.scale;
  std::string md = "# Beyond the paper's 3x3 grids: the scaling study\n\n";
  md += "Made by `lamas reproduce --experiment scaling --scale " + s.name + " --seed " + std::to_string(r.seed) +
        " --threads " + std::to_string(r.threads) + "`: " + std::to_string(s.runs) + " runs per (game, learner), " +
        "NashConv judged exactly at " + std::to_string(s.checkpoints) + " evenly spaced checkpoints per run. " +
        "Wall " + Fixed(r.wall_seconds, 1) + " s, CPU " + Fixed(r.cpu_seconds, 1) + " s, 1-minute load " +
        Fixed(r.load_before, 2) + " before and " + Fixed(r.load_after, 2) + " after.\n\n";
  md += "Definitions: *NashConv* is the sum over agents of best-response value minus value of the greedy joint "
        "policy from the start state (gamma 0.99, stationary deterministic policies); *solved* means NashConv <= 0.01 "
        "at the end of the run; *episodes/CPU-s to <= 0.01* is the first checkpoint from which NashConv stays <= 0.01 "
        "to the end (runs that got there; CPU seconds of learning on one thread, judging excluded); *Nash path* is "
        "the grid criterion of nash_path.hpp, judged after every episode, reached and kept; *locked*: the final greedy "
        "rollout cycles through certain automata; *touched*: automata moved off uniform; *certain*: automata with a "
        "probability >= 0.99. Intervals are 95% (Wilson for rates, normal for means).\n\n";
  md += "## The ladder\n\n| game | non-terminal states | automata | episodes per run | what |\n|---|---|---|---|---|\n";
  for (std::size_t g = 0; g < s.games.size(); ++g) {
    for (const ScalingCell& c : r.cells) {
      if (c.game != static_cast<int>(g) || c.runs.empty()) continue;
      md += "| " + s.games[g].name + " | " + std::to_string(c.runs.front().states) + " | " +
            std::to_string(c.runs.front().automata) + " | " + std::to_string(s.games[g].episodes) + " | " +
            s.games[g].summary + " |\n";
      break;
    }
  }
  md += "\nThe games are written beside this report (`*.grid`, `random50.textproto` = run 0's game).\n";
  for (std::size_t g = 0; g < s.games.size(); ++g) {
    md += "\n## " + s.games[g].name + "\n\n";
    md += "| learner | solved | final NashConv | episodes to <= 0.01 (median) | CPU-s to <= 0.01 (median) |"
          " Nash path | episodes to Nash path (median) | CPU-s to Nash path (median) | locked | touched after 1/" +
          std::to_string(s.checkpoints) + " | certain at end | CPU-s per run |\n|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const ScalingCell& c : r.cells) {
      if (c.game != static_cast<int>(g)) continue;
      md += "| " + VariantOf(r, c).label + " | ";
      if (!c.skipped.empty()) {
        md += "n/a: " + c.skipped + " |||||||||||\n";
        continue;
      }
      const int n = static_cast<int>(c.runs.size());
      const bool grid = s.games[g].grid;
      md += std::to_string(c.solved()) + "/" + std::to_string(n) + " | " +
            Ci(MeanWithCi(Column(c.runs, [](const ScalingRun& run) { return run.final_nash_conv; })), 2) + " | " +
            Median(Column(c.runs, EpisodesToSolved), 0) + " | " + Median(Column(c.runs, SecondsToSolved), 3) + " | " +
            (grid ? std::to_string(c.nash_paths()) + "/" + std::to_string(n) : "-") + " | " +
            (grid ? Median(Column(c.runs, EpisodesToPath), 0) : "-") + " | " +
            (grid ? Median(Column(c.runs, SecondsToPath), 3) : "-") + " | " +
            (grid && IsLa(c) ? std::to_string(c.locked()) + "/" + std::to_string(n) : "-") + " | ";
      if (IsLa(c)) {
        const Trace touched = [](const ScalingRun& run) -> const std::vector<double>& { return run.touched; };
        const Trace certain = [](const ScalingRun& run) -> const std::vector<double>& { return run.certain; };
        md += Fixed(AtCheckpoint(c, touched, 1).mean, 2) + " | " +
              Fixed(AtCheckpoint(c, certain, c.checkpoint_episodes.size() - 1).mean, 2) + " | ";
      } else {
        md += "- | - | ";
      }
      md += Fixed(MeanWithCi(Column(c.runs, [](const ScalingRun& run) { return run.seconds; })).mean, 2) + " |\n";
    }
  }
  md += "\n## Figures\n\n";
  if (!figures_note.empty()) md += "Figures skipped: " + figures_note + ".\n\n";
  for (const FigureEntry& f : AllFigures(r)) md += "* " + f.title + ": [" + f.file + "](" + f.file + ") (data " + f.csv + ")\n";
  return md;
}

}  // namespace lamas
