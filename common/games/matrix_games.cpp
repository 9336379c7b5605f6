// Matrix games become one-state tabular games: the stage "stage" loops to itself,
// so the same tables, validation and export serve them as every game file.
#include "common/games/matrix_games.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "common/core/error.hpp"
#include "common/games/game_file.hpp"
#include "common/proto/markov_game.pb.h"

namespace lamas {
namespace {

constexpr int kPlayers = 2;

std::string Num(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

std::string PadLeft(const std::string& text, std::size_t width) {
  return std::string(width > text.size() ? width - text.size() : 0, ' ') + text;
}

// The payoff bimatrix, one cell "r1, r2" per joint action, rows = player 1.
std::string RenderBimatrix(const MatrixGameSpec& spec) {
  const std::size_t rows = spec.row_actions.size();
  const std::size_t columns = spec.column_actions.size();
  std::vector<std::string> cells(rows * columns);
  std::size_t width = 0;
  for (std::size_t k = 0; k < cells.size(); ++k) {
    cells[k] = Num(spec.payoff[0][k]) + ", " + Num(spec.payoff[1][k]);
    width = std::max(width, cells[k].size());
  }
  for (const std::string& name : spec.column_actions) width = std::max(width, name.size());
  std::size_t label = 0;
  for (const std::string& name : spec.row_actions) label = std::max(label, name.size());

  std::string out = spec.name + " (rows: player 1, columns: player 2; payoffs p1, p2)\n";
  out += std::string(label, ' ');
  for (const std::string& name : spec.column_actions) out += "   " + PadLeft(name, width);
  for (std::size_t r = 0; r < rows; ++r) {
    out += '\n';
    out += PadLeft(spec.row_actions[r], label);
    for (std::size_t c = 0; c < columns; ++c) out += "   " + PadLeft(cells[r * columns + c], width);
  }
  return out;
}

void CheckSpec(const MatrixGameSpec& spec) {
  const std::string where = "matrix game '" + spec.name + "': ";
  if (spec.row_actions.empty() || spec.column_actions.empty()) {
    throw UsageError(where + "each player needs at least one action");
  }
  const std::size_t cells = spec.row_actions.size() * spec.column_actions.size();
  if (spec.payoff.size() != kPlayers) throw UsageError(where + "payoff needs one table per player");
  for (int p = 0; p < kPlayers; ++p) {
    const std::vector<double>& table = spec.payoff[p];
    if (table.size() != cells) {
      throw UsageError(where + "payoff[" + std::to_string(p) + "] has " +
                       std::to_string(table.size()) + " entries, expected rows x columns = " +
                       std::to_string(cells));
    }
    if (!std::all_of(table.begin(), table.end(), [](double x) { return std::isfinite(x); })) {
      throw UsageError(where + "payoff[" + std::to_string(p) + "] has a non-finite entry");
    }
    if (*std::min_element(table.begin(), table.end()) ==
        *std::max_element(table.begin(), table.end())) {
      throw UsageError(where + "payoff[" + std::to_string(p) +
                       "] is constant; reward bounds need min < max");
    }
  }
}

proto::MarkovGameDef MatrixDefinition(const MatrixGameSpec& spec) {
  proto::MarkovGameDef def;
  def.set_name(spec.name);
  def.set_num_agents(kPlayers);
  for (const std::vector<double>& table : spec.payoff) {
    proto::RewardRange& range = *def.add_reward_bounds();
    range.set_min(*std::min_element(table.begin(), table.end()));
    range.set_max(*std::max_element(table.begin(), table.end()));
  }
  def.set_start_state(0);
  proto::State& stage = *def.add_states();
  stage.set_name("stage");
  stage.set_picture(RenderBimatrix(spec));
  for (const auto* actions : {&spec.row_actions, &spec.column_actions}) {
    stage.add_agent_actions()->mutable_names()->Add(actions->begin(), actions->end());
  }
  const int columns = static_cast<int>(spec.column_actions.size());
  for (int r = 0; r < static_cast<int>(spec.row_actions.size()); ++r) {
    for (int c = 0; c < columns; ++c) {
      proto::JointTransition& transition = *stage.add_transitions();
      transition.add_joint_action(r);
      transition.add_joint_action(c);
      proto::Outcome& outcome = *transition.add_outcomes();
      outcome.set_probability(1.0);
      outcome.set_next_state(0);
      for (const std::vector<double>& table : spec.payoff) outcome.add_reward(table[r * columns + c]);
    }
  }
  return def;
}

MatrixGameSpec Symmetric(std::string name, std::vector<std::string> actions,
                         std::vector<double> row_payoff, std::vector<double> column_payoff) {
  std::vector<std::string> columns = actions;
  return {std::move(name), std::move(actions), std::move(columns),
          {std::move(row_payoff), std::move(column_payoff)}};
}

}  // namespace

const std::vector<std::string>& MatrixGameNames() {
  static const std::vector<std::string> names = {"pd", "coordination", "climbing", "pennies"};
  return names;
}

MatrixGameSpec MatrixGameSpecByName(const std::string& name) {
  if (name == "pd") {
    // (C,C) = (3,3), (C,D) = (0,5), (D,C) = (5,0), (D,D) = (1,1).
    return Symmetric(name, {"C", "D"}, {3, 0, 5, 1}, {3, 5, 0, 1});
  }
  if (name == "coordination") return Symmetric(name, {"A", "B"}, {1, 0, 0, 1}, {1, 0, 0, 1});
  if (name == "climbing") {
    // Claus & Boutilier (1998), identical payoffs.
    const std::vector<double> payoff = {11, -30, 0, -30, 7, 6, 0, 0, 5};
    return Symmetric(name, {"a", "b", "c"}, payoff, payoff);
  }
  if (name == "pennies") {
    // Player 1 wins on a match, player 2 on a mismatch (zero-sum).
    return Symmetric(name, {"H", "T"}, {1, -1, -1, 1}, {-1, 1, 1, -1});
  }
  std::string known;
  for (const std::string& n : MatrixGameNames()) {
    if (!known.empty()) known += ", ";
    known += n;
  }
  throw UsageError("unknown matrix game '" + name + "': expected one of " + known);
}

GamePtr MakeMatrixGame(const MatrixGameSpec& spec) {
  CheckSpec(spec);
  return GameFromDefinition(MatrixDefinition(spec), "matrix game '" + spec.name + "'");
}

}  // namespace lamas
