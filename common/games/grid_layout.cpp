// ParseGridLayout and FormatGridLayout: the text form of a GridSpec (the format is
// in grid_game.hpp). Every error is one line naming the layout line at fault.
#include <array>
#include <charconv>
#include <cmath>
#include <functional>
#include <map>
#include <string_view>

#include "common/core/error.hpp"
#include "common/games/grid_game.hpp"
#include "common/games/grid_spec_check.hpp"

namespace lamas {
namespace {

std::string_view Trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string_view::npos) return {};
  return s.substr(first, s.find_last_not_of(" \t\r") - first + 1);
}

[[noreturn]] void Fail(const std::string& lines, const std::string& what) {
  throw UsageError("grid layout " + lines + ": " + what);
}

std::string Line(int line) { return "line " + std::to_string(line); }

double ParseNumber(const std::string& where, std::string_view key, std::string_view value) {
  double v = 0.0;
  const char* end = value.data() + value.size();
  const auto [ptr, ec] = std::from_chars(value.data(), end, v);
  if (value.empty() || ec != std::errc() || ptr != end || !std::isfinite(v)) {
    Fail(where, std::string(key) + " must be a finite number, got '" + std::string(value) + "'");
  }
  return v;
}

struct CellMarks {
  bool wall = false;
  bool barrier = false;
};

// Where an agent's start or goal was seen.
struct Mark {
  int line = 0;  // 0: not seen
  int row = 0;
  int column = 0;
};

class LayoutParser {
 public:
  GridSpec parse(const std::string& text);

 private:
  void header(int line, std::string_view key, std::string_view value);
  void row(int line, std::string_view text);
  CellMarks cell(int line, std::string_view token, int column);
  void place(int line, std::array<Mark, kMaxGridAgents>& marks, int agent, char letter,
             const char* what, int column);
  GridSpec build();
  std::string grid_lines() const;

  GridSpec spec_;
  std::map<std::string, int, std::less<>> header_line_;
  std::vector<std::vector<CellMarks>> rows_;
  std::vector<int> row_line_;
  std::array<Mark, kMaxGridAgents> starts_{}, goals_{};
  int last_line_ = 1;
};

GridSpec LayoutParser::parse(const std::string& text) {
  int number = 0;
  for (std::size_t begin = 0; begin <= text.size();) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string::npos) end = text.size();
    const std::string_view line = Trim(std::string_view(text).substr(begin, end - begin));
    begin = end + 1;
    ++number;
    if (line.empty() || line.starts_with("//")) continue;
    last_line_ = number;
    const auto colon = line.find(':');
    if (colon == std::string_view::npos) {
      row(number, line);
    } else {
      header(number, Trim(line.substr(0, colon)), Trim(line.substr(colon + 1)));
    }
  }
  return build();
}

void LayoutParser::header(int line, std::string_view key, std::string_view value) {
  const std::string where = Line(line);
  if (!rows_.empty()) Fail(where, "header line after the grid rows");
  if (const auto it = header_line_.find(key); it != header_line_.end()) {
    Fail(where, "duplicate key '" + std::string(key) + "' (first on line " +
                    std::to_string(it->second) + ")");
  }
  header_line_.emplace(std::string(key), line);
  if (key == "name") {
    spec_.name = value;
  } else if (key == "goal_reward") {
    spec_.goal_reward = ParseNumber(where, key, value);
  } else if (key == "collision_reward") {
    spec_.collision_reward = ParseNumber(where, key, value);
  } else if (key == "step_reward") {
    spec_.step_reward = ParseNumber(where, key, value);
  } else if (key == "barrier_probability") {
    spec_.barrier_probability = ParseNumber(where, key, value);
  } else if (key == "two_way_barrier") {
    if (value != "true" && value != "false") {
      Fail(where, "two_way_barrier must be true or false, got '" + std::string(value) + "'");
    }
    spec_.two_way_barrier = value == "true";
  } else {
    Fail(where, "unknown key '" + std::string(key) +
                    "' (expected name, goal_reward, collision_reward, step_reward, "
                    "barrier_probability or two_way_barrier)");
  }
}

void LayoutParser::row(int line, std::string_view text) {
  std::vector<CellMarks> cells;
  for (std::size_t pos = 0; pos < text.size();) {
    const std::size_t begin = text.find_first_not_of(" \t", pos);
    if (begin == std::string_view::npos) break;
    std::size_t end = text.find_first_of(" \t", begin);
    if (end == std::string_view::npos) end = text.size();
    cells.push_back(cell(line, text.substr(begin, end - begin), int(cells.size())));
    pos = end;
  }
  if (!rows_.empty() && cells.size() != rows_.front().size()) {
    Fail(Line(line), "row has " + std::to_string(cells.size()) + " cells, expected " +
                         std::to_string(rows_.front().size()) + " like line " +
                         std::to_string(row_line_.front()));
  }
  rows_.push_back(std::move(cells));
  row_line_.push_back(line);
}

CellMarks LayoutParser::cell(int line, std::string_view token, int column) {
  const std::string where = Line(line);
  std::string quoted = "'";
  quoted.append(token).push_back('\'');
  CellMarks marks;
  if (token == ".") return marks;
  for (std::size_t k = 0; k < token.size(); ++k) {
    const char ch = token[k];
    if (token.find(ch) != k) Fail(where, std::string("repeated '") + ch + "' in cell " + quoted);
    if (ch == '#') {
      marks.wall = true;
    } else if (ch == '^') {
      marks.barrier = true;
    } else if (ch >= 'A' && ch < 'A' + kMaxGridAgents) {
      place(line, starts_, ch - 'A', ch, "start", column);
    } else if (ch >= 'a' && ch < 'a' + kMaxGridAgents) {
      place(line, goals_, ch - 'a', ch, "goal", column);
    } else if (ch == '.') {
      Fail(where, "'.' must stand alone, got cell " + quoted);
    } else {
      Fail(where, std::string("unknown mark '") + ch + "' in cell " + quoted +
                      " (expected '.', '#', A-D, a-d or '^')");
    }
  }
  return marks;
}

void LayoutParser::place(int line, std::array<Mark, kMaxGridAgents>& marks, int agent, char letter,
                         const char* what, int column) {
  Mark& mark = marks[agent];
  if (mark.line != 0) {
    Fail(Line(line), std::string("second ") + what + " for agent " + std::to_string(agent + 1) +
                         " ('" + letter + "'), the first is on line " + std::to_string(mark.line));
  }
  mark = {line, int(rows_.size()), column};
}

std::string LayoutParser::grid_lines() const {
  if (row_line_.empty()) return "lines 1-" + std::to_string(last_line_);
  return "lines " + std::to_string(row_line_.front()) + "-" + std::to_string(row_line_.back());
}

GridSpec LayoutParser::build() {
  if (rows_.empty()) Fail(grid_lines(), "the layout has no grid rows");
  spec_.height = int(rows_.size());
  spec_.width = int(rows_.front().size());
  const auto cell_of = [&](int row, int column) { return (spec_.height - 1 - row) * spec_.width + column; };
  const int cells = spec_.width * spec_.height;
  spec_.walls.assign(cells, false);
  spec_.barriers.assign(cells, false);
  for (int r = 0; r < spec_.height; ++r) {
    for (int x = 0; x < spec_.width; ++x) {
      spec_.walls[cell_of(r, x)] = rows_[r][x].wall;
      spec_.barriers[cell_of(r, x)] = rows_[r][x].barrier;
    }
  }
  int n = 0;
  for (int a = 0; a < kMaxGridAgents; ++a) {
    if (starts_[a].line != 0 || goals_[a].line != 0) n = a + 1;
  }
  for (int a = 0; a < n; ++a) {
    const std::string agent = "agent " + std::to_string(a + 1);
    if (starts_[a].line == 0) Fail(grid_lines(), agent + " has no start ('" + char('A' + a) + "')");
    if (goals_[a].line == 0) Fail(grid_lines(), agent + " has no goal ('" + char('a' + a) + "')");
    spec_.starts.push_back(cell_of(starts_[a].row, starts_[a].column));
    spec_.goals.push_back(cell_of(goals_[a].row, goals_[a].column));
  }
  spec_.num_agents = n;
  if (const auto problem = FindGridSpecProblem(spec_)) {
    std::string where = grid_lines();
    if (problem->cell >= 0) {
      where = Line(row_line_[spec_.height - 1 - spec_.y_of(problem->cell)]);
    } else if (const auto it = header_line_.find(problem->field); it != header_line_.end()) {
      where = Line(it->second);
    }
    Fail(where, problem->text);
  }
  return spec_;
}

}  // namespace

GridSpec ParseGridLayout(const std::string& text) { return LayoutParser().parse(text); }

std::string FormatGridLayout(const GridSpec& spec) {
  const std::size_t cells = std::size_t(spec.width) * spec.height;
  LAMAS_CHECK(spec.walls.size() == cells && spec.barriers.size() == cells &&
                  int(spec.starts.size()) == spec.num_agents &&
                  int(spec.goals.size()) == spec.num_agents,
              "a consistent GridSpec");
  const GridSpec defaults;
  std::string out = "name: " + spec.name + "\n";
  const std::pair<const char*, std::pair<double, double>> numbers[] = {
      {"goal_reward", {spec.goal_reward, defaults.goal_reward}},
      {"collision_reward", {spec.collision_reward, defaults.collision_reward}},
      {"step_reward", {spec.step_reward, defaults.step_reward}},
      {"barrier_probability", {spec.barrier_probability, defaults.barrier_probability}}};
  for (const auto& [key, value] : numbers) {
    if (value.first != value.second) out += std::string(key) + ": " + FormatGridNumber(value.first) + "\n";
  }
  if (spec.two_way_barrier) out += "two_way_barrier: true\n";

  std::vector<std::string> tokens(cells);
  for (std::size_t c = 0; c < cells; ++c) {
    for (int i = 0; i < spec.num_agents; ++i) {
      if (spec.starts[i] == int(c)) tokens[c] += char('A' + i);
    }
    for (int i = 0; i < spec.num_agents; ++i) {
      if (spec.goals[i] == int(c)) tokens[c] += char('a' + i);
    }
    if (spec.walls[c]) tokens[c] += '#';
    if (spec.barriers[c]) tokens[c] += '^';
    if (tokens[c].empty()) tokens[c].push_back('.');
  }
  std::size_t column = 0;
  for (const std::string& t : tokens) column = std::max(column, t.size() + 2);
  for (int y = spec.height - 1; y >= 0; --y) {
    std::string line;
    for (int x = 0; x < spec.width; ++x) {
      const std::string& t = tokens[spec.cell(x, y)];
      line += t;
      if (x + 1 < spec.width) line.append(column - t.size(), ' ');
    }
    out += line + "\n";
  }
  return out;
}

}  // namespace lamas
