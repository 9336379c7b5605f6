#include "common/persistence/checkpoint_table.hpp"

#include <cmath>
#include <sstream>
#include <vector>

#include "common/core/error.hpp"
#include "common/persistence/checkpoint.hpp"

namespace lamas {
namespace {

std::string Number(double value) {
  std::ostringstream out;
  out.precision(17);
  out << value;
  return out.str();
}

// A field from a file, safe to quote in a one-line message.
std::string Quoted(const std::string& text) {
  std::string out;
  for (const char ch : text.substr(0, 64)) out += (ch >= 0x20 && ch < 0x7f) ? ch : '?';
  return "'" + out + (text.size() > 64 ? "...'" : "'");
}

// The same checks, in the same floating-point order, as ProbabilityTable::assign.
std::string CheckAutomaton(const proto::StoreCheckpoint& checkpoint, const ProbabilityTable& table,
                           AutomatonId id) {
  const std::int32_t begin = table.offsets()[id], end = table.offsets()[id + 1];
  const std::string where = "automaton " + std::to_string(id) + " (probabilities " +
                            std::to_string(begin) + ".." + std::to_string(end - 1) + ")";
  double sum = 0.0;
  for (std::int32_t k = begin; k < end; ++k) {
    const double v = checkpoint.probabilities(k);
    if (!(std::isfinite(v) && v >= 0.0 && v <= 1.0)) {
      return where + " has probability " + Number(v) + " outside [0, 1]";
    }
    sum += v;
  }
  if (!(std::abs(sum - 1.0) <= 1e-9)) return where + " sums to " + Number(sum) + ", not 1";
  return "";
}


}  // namespace

std::string ProbabilityHash(const proto::StoreCheckpoint& checkpoint) {
  Sha256 sha;
  sha.update_doubles({checkpoint.probabilities().data(),
                      static_cast<std::size_t>(checkpoint.probabilities_size())});
  return sha.hex_digest();
}

std::string CheckState(std::int64_t state, const MarkovGame& game, const std::string& field) {
  if (state < 0 || state >= game.num_states()) {
    return field + " " + std::to_string(state) + " is not a state of the game (0.." +
           std::to_string(game.num_states() - 1) + ")";
  }
  if (game.is_terminal(static_cast<StateId>(state))) {
    return field + " " + std::to_string(state) + " is a terminal state";
  }
  return "";
}

std::string LayoutSha256(const ProbabilityTable& table) {
  std::vector<std::uint8_t> bytes;
  bytes.reserve(4 * table.offsets().size());
  for (const std::int32_t offset : table.offsets()) {  // each offset little-endian
    const auto u = static_cast<std::uint32_t>(offset);
    for (int shift = 0; shift < 32; shift += 8)
      bytes.push_back(static_cast<std::uint8_t>(u >> shift));
  }
  Sha256 sha;
  sha.update(bytes);
  return sha.hex_digest();
}

proto::StoreCheckpoint CheckpointFromTable(const ProbabilityTable& table,
                                           const std::string& game_hash) {
  proto::StoreCheckpoint checkpoint;
  checkpoint.set_format_version(kCheckpointFormatVersion);
  checkpoint.set_game_hash(game_hash);
  checkpoint.set_num_automata(static_cast<std::uint32_t>(table.num_automata()));
  checkpoint.set_layout_sha256(LayoutSha256(table));
  const std::span<const double> values = table.values();
  checkpoint.mutable_probabilities()->Assign(values.begin(), values.end());
  checkpoint.set_table_sha256(table.sha256());
  checkpoint.set_old_state(kNoState);
  return checkpoint;
}

std::string ValidateAgainst(const proto::StoreCheckpoint& checkpoint, const ProbabilityTable& table,
                            const std::string& game_hash) {
  if (checkpoint.format_version() != kCheckpointFormatVersion) {
    return "format_version " + std::to_string(checkpoint.format_version()) + ", expected " +
           std::to_string(kCheckpointFormatVersion);
  }
  if (checkpoint.game_hash() != game_hash) {
    return "game hash " + Quoted(checkpoint.game_hash()) + " is not this run's game (" +
           game_hash + ")";
  }
  if (checkpoint.num_automata() != static_cast<std::uint32_t>(table.num_automata()) ||
      checkpoint.layout_sha256() != LayoutSha256(table)) {
    return "table layout differs from this game's (" + std::to_string(checkpoint.num_automata()) +
           " automata, expected " + std::to_string(table.num_automata()) + ")";
  }
  if (static_cast<std::size_t>(checkpoint.probabilities_size()) != table.num_probabilities()) {
    return "holds " + std::to_string(checkpoint.probabilities_size()) + " probabilities, expected " +
           std::to_string(table.num_probabilities());
  }
  for (AutomatonId id = 0; id < table.num_automata(); ++id) {
    if (std::string problem = CheckAutomaton(checkpoint, table, id); !problem.empty()) {
      return problem;
    }
  }
  if (checkpoint.table_sha256() != ProbabilityHash(checkpoint)) {
    return "table_sha256 does not match its probabilities";
  }
  if (!std::isfinite(checkpoint.k())) return "K is not finite";
  return "";
}

std::string ValidatePositions(const proto::StoreCheckpoint& checkpoint, const MarkovGame& game) {
  if (checkpoint.old_state() != kNoState) {
    if (std::string problem = CheckState(checkpoint.old_state(), game, "old_state");
        !problem.empty()) {
      return problem;
    }
  }
  for (int g = 0; g < checkpoint.dummy_positions_size(); ++g) {
    const std::string field = "dummy group " + std::to_string(g) + " position";
    if (std::string problem = CheckState(checkpoint.dummy_positions(g), game, field);
        !problem.empty()) {
      return problem;
    }
  }
  return "";
}

void RestoreTable(const proto::StoreCheckpoint& checkpoint, ProbabilityTable& table) {
  RestoreAutomata(checkpoint, 0, table.num_automata(), table);
}

void RestoreAutomata(const proto::StoreCheckpoint& checkpoint, AutomatonId first, AutomatonId end,
                     ProbabilityTable& table) {
  LAMAS_CHECK(checkpoint.num_automata() == static_cast<std::uint32_t>(table.num_automata()) &&
                  static_cast<std::size_t>(checkpoint.probabilities_size()) ==
                      table.num_probabilities() && 0 <= first && first <= end && end <= table.num_automata(),
              "RestoreTable needs a checkpoint validated against this table");
  const double* values = checkpoint.probabilities().data();
  for (AutomatonId id = first; id < end; ++id) {
    table.assign(id, {values + table.offsets()[id], static_cast<std::size_t>(table.num_actions(id))});
  }
}

}  // namespace lamas
