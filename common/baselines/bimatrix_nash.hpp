// File: bimatrix_nash.hpp
// Nash equilibria of two-player bimatrix games (A, B): the row player gets x'Ay,
// the column player x'By. Nash-Q (Hu & Wellman 2003, section 4) solves one such
// stage game per update, built from the legal actions only (2x2 to 4x4 in the
// grid games), so the solvers target small games (up to about 8x8).
//
// * LemkeHowson: complementary pivoting (Lemke & Howson 1964; von Stengel's
//   formulation with the best-response polytopes P = {x >= 0, B'x <= 1} and
//   Q = {y >= 0, Ay <= 1}) on two tableaux, with the lexicographic ratio test so
//   that degenerate games (payoff ties, e.g. an all-zero initial Q table) never
//   cycle. Labels 0..m-1 are the row actions, m..m+n-1 the column actions.
// * SupportEnumeration: every extreme equilibrium, found as the completely
//   labelled vertex pairs of P x Q (each vertex is a support pair with its
//   indifference system solved, so in a nondegenerate game this is exactly the
//   support enumeration and gives every equilibrium; in a degenerate game the
//   equilibria form polytopes and their vertices are returned).
// * AllEquilibria: the deduplicated union in a FIXED ORDER, which defines Nash-Q's
//   "first" and "second" equilibrium: the results of LemkeHowson for initial labels
//   0, 1, ..., m+n-1 in that order (each new one appended), then the
//   SupportEnumeration results not found by Lemke-Howson, in its order: row
//   player's vertices by support bitmask ascending (bit k = action k), then by the
//   bitmask of the column player's actions that are tight best responses; for
//   each, the column player's vertices in the same order.
//
// Payoffs are shifted and scaled per player to [1, 2] first (equilibria are
// invariant under positive affine maps), which makes the polytopes bounded and the
// tolerances scale-free.
//
// Example:
//   Eigen::MatrixXd A(2, 2), B(2, 2);
//   A << 1, -1, -1, 1;  B = -A;                 // matching pennies
//   BimatrixEquilibrium e = LemkeHowson(A, B, 0);  // x = y = (1/2, 1/2)
#pragma once

#include <Eigen/Dense>
#include <cstddef>
#include <vector>

namespace lamas {

struct BimatrixEquilibrium {
  Eigen::VectorXd x;    // row player's mixed strategy
  Eigen::VectorXd y;    // column player's mixed strategy
  double value1 = 0.0;  // x'Ay
  double value2 = 0.0;  // x'By
};

// Two profiles closer than this (max-norm on x and y) are the same equilibrium.
inline constexpr double kSameEquilibrium = 1e-9;

BimatrixEquilibrium LemkeHowson(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                int initial_label);
std::vector<BimatrixEquilibrium> SupportEnumeration(const Eigen::MatrixXd& A,
                                                    const Eigen::MatrixXd& B);
std::vector<BimatrixEquilibrium> AllEquilibria(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B);
// AllEquilibria(A, B)[index], or its last element if there are fewer, computing
// only as much of the order as it needs (no enumeration once enough Lemke-Howson
// paths have given distinct equilibria).
BimatrixEquilibrium EquilibriumAt(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                  std::size_t index);

// The largest payoff gain of a pure deviation by either player from (x, y); <= 0
// (up to rounding) exactly at an equilibrium.
double MaxDeviationGain(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                        const Eigen::VectorXd& x, const Eigen::VectorXd& y);

}  // namespace lamas
