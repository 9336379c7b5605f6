// File: checkpoint_table.hpp
// The probability table inside a StoreCheckpoint (design section 4): capture,
// validation against the run a process is about to resume, and a bit-exact
// restore through ProbabilityTable::assign. A checkpoint is accepted only when
// it belongs to the same game and table layout and every automaton's vector is
// finite, in [0, 1] and sums to 1 within 1e-9 (summed as assign sums it), so an
// accepted checkpoint can never break the table's invariants.
//
// Example:
//   proto::StoreCheckpoint ckpt = CheckpointFromTable(table, GameHash(*game));
//   ...
//   if (std::string why = ValidateAgainst(ckpt, table, GameHash(*game)); !why.empty())
//     throw UsageError("checkpoint store.ckpt: " + why);
//   RestoreTable(ckpt, table);   // table.sha256() == ckpt.table_sha256()
#pragma once

#include <string>

#include "common/automata/probability_table.hpp"
#include "common/core/markov_game.hpp"
#include "common/proto/checkpoint.pb.h"

namespace lamas {

// Hex SHA-256 of the table's offsets, each an int32 little-endian: two tables
// with equal layout hashes hold the same automata with the same action counts.
std::string LayoutSha256(const ProbabilityTable& table);
// The SHA-256 of a checkpoint's probabilities: what its table_sha256 must be
// (ProbabilityTable::sha256 of the table they restore).
std::string ProbabilityHash(const proto::StoreCheckpoint& checkpoint);

// A checkpoint holding the table (probabilities, layout, fingerprint) and the
// format version and game hash; the caller fills in the run position.
proto::StoreCheckpoint CheckpointFromTable(const ProbabilityTable& table,
                                           const std::string& game_hash);

// "" when `checkpoint` can be restored into `table` for the game `game_hash`;
// otherwise one phrase naming what is wrong, e.g.
// "automaton 12 (probabilities 36..39) sums to 0.75, not 1".
std::string ValidateAgainst(const proto::StoreCheckpoint& checkpoint, const ProbabilityTable& table,
                            const std::string& game_hash);

// "" when `state` is a non-terminal state of `game`; otherwise what is wrong,
// naming `field` ("old_state 9 is a terminal state").
std::string CheckState(std::int64_t state, const MarkovGame& game, const std::string& field);

// "" when the run position's states (old_state, dummy group positions) are
// non-terminal states of `game` (old_state may be -1, unknown); otherwise what
// is wrong.
std::string ValidatePositions(const proto::StoreCheckpoint& checkpoint, const MarkovGame& game);

// Overwrites every automaton of `table`. `checkpoint` must have passed
// ValidateAgainst for this table (a contract check otherwise).
void RestoreTable(const proto::StoreCheckpoint& checkpoint, ProbabilityTable& table);
// Overwrites the automata [first, end) only (a store partition's own part).
void RestoreAutomata(const proto::StoreCheckpoint& checkpoint, AutomatonId first, AutomatonId end,
                     ProbabilityTable& table);

}  // namespace lamas
