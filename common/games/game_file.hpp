// File: game_file.hpp
// General finite Markov games as data: the protobuf schema
// common/proto/markov_game.proto (message lamas.proto.MarkovGameDef), read from
// protobuf text format. Every game can be exported to that form, so any game can
// travel on the wire or be saved, and loading the export gives identical runs.
//
// Validation names the offending field and state, e.g.
//   "game.textproto: state 12 ("(0 2)") joint action [1 3]: outcome probabilities
//    sum to 0.9, not 1"
#pragma once

#include <string>

#include "common/core/markov_game.hpp"

namespace lamas {
namespace proto {
class MarkovGameDef;
}

// Throws UsageError (one line, naming the file, the field and the state).
GamePtr LoadGameFile(const std::string& path);
GamePtr GameFromText(const std::string& textproto, const std::string& source_name);
GamePtr GameFromDefinition(const proto::MarkovGameDef& def, const std::string& source_name);

// Enumerates the game's full model.
proto::MarkovGameDef ToDefinition(const MarkovGame& game);
std::string ToText(const MarkovGame& game);

// The deterministic binary encoding of a definition (what GameHash hashes and
// a GameSpec carries for a tabular game).
std::string DeterministicBytes(const proto::MarkovGameDef& def);

// SHA-256 (hex) of the deterministic binary encoding of ToDefinition(game).
std::string GameHash(const MarkovGame& game);

}  // namespace lamas
