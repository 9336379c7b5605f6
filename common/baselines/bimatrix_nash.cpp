#include "common/baselines/bimatrix_nash.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>

#include "common/core/error.hpp"

namespace lamas {
namespace {

// On the normalised [1, 2] payoff scale.
constexpr double kPivotEpsilon = 1e-12;  // smallest usable pivot element
constexpr double kTie = 1e-12;           // lexicographic ratio components this close are equal
constexpr double kFeasible = 1e-9;       // slack allowed on a polytope constraint
constexpr int kMaxPivots = 10000;
constexpr int kMaxActions = 16;
constexpr double kSingular = 1e-10;  // pivot magnitude below which a vertex system is singular

// Heap-free storage for the vertex solves, the hot loop of SupportEnumeration.
using SmallMatrix =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxActions, kMaxActions>;
using SmallVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxActions, 1>;
using TableauMatrix =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxActions, 2 * kMaxActions + 1>;

void CheckGame(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B) {
  LAMAS_CHECK(A.rows() > 0 && A.cols() > 0, "empty bimatrix game");
  LAMAS_CHECK(A.rows() == B.rows() && A.cols() == B.cols(), "A and B differ in shape");
  LAMAS_CHECK(A.rows() <= kMaxActions && A.cols() <= kMaxActions, "bimatrix game too large");
  LAMAS_CHECK(A.allFinite() && B.allFinite(), "non-finite payoff");
}

// A positive affine image in [1, 2]: same equilibria, bounded polytopes.
SmallMatrix Normalised(const Eigen::MatrixXd& M) {
  const double lo = M.minCoeff();
  const double range = M.maxCoeff() - lo;
  if (range <= 0.0) return SmallMatrix::Ones(M.rows(), M.cols());
  return ((M.array() - lo) / range + 1.0).matrix();
}

// The polytope data of both players: Q = {y >= 0, a y <= 1}, P = {x >= 0, bt x <= 1}.
struct NormalisedGame {
  SmallMatrix a;
  SmallMatrix bt;
  int m = 0;
  int n = 0;
};

NormalisedGame Normalise(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B) {
  CheckGame(A, B);
  return {Normalised(A), Normalised(B).transpose(), static_cast<int>(A.rows()),
          static_cast<int>(A.cols())};
}

BimatrixEquilibrium MakeEquilibrium(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                    Eigen::VectorXd x, Eigen::VectorXd y) {
  x = x.cwiseMax(0.0);
  y = y.cwiseMax(0.0);
  LAMAS_CHECK(x.sum() > 0.0 && y.sum() > 0.0, "equilibrium with an empty support");
  x /= x.sum();
  y /= y.sum();
  BimatrixEquilibrium e{x, y, x.dot(A * y), x.dot(B * y)};
  return e;
}

bool SameEquilibrium(const BimatrixEquilibrium& a, const BimatrixEquilibrium& b) {
  return (a.x - b.x).cwiseAbs().maxCoeff() <= kSameEquilibrium &&
         (a.y - b.y).cwiseAbs().maxCoeff() <= kSameEquilibrium;
}

void AppendIfNew(std::vector<BimatrixEquilibrium>& all, const BimatrixEquilibrium& e) {
  for (const BimatrixEquilibrium& seen : all) {
    if (SameEquilibrium(seen, e)) return;
  }
  all.push_back(e);
}

// One of the two Lemke-Howson tableaux: row r reads basic = rhs - sum(t(r, k) * k)
// over the nonbasic variables k, columns indexed by label, the last column the rhs.
struct Tableau {
  TableauMatrix t;
  std::vector<int> basis;    // label of each row's basic variable
  std::vector<int> initial;  // the initial basis: its columns hold the basis inverse

  int rhs() const { return static_cast<int>(t.cols()) - 1; }

  // Lexicographic minimum ratio row for entering column e (von Stengel 2002, 3.4).
  int leaving_row(int e) const {
    int best = -1;
    for (int r = 0; r < t.rows(); ++r) {
      if (t(r, e) <= kPivotEpsilon) continue;
      if (best < 0 || lex_less(r, best, e)) best = r;
    }
    LAMAS_CHECK(best >= 0, "Lemke-Howson ray: unbounded polytope");
    return best;
  }

  bool lex_less(int r, int s, int e) const {
    const auto key = [&](int row, int k) {
      const int col = k == 0 ? rhs() : initial[k - 1];
      return t(row, col) / t(row, e);
    };
    for (int k = 0; k <= static_cast<int>(initial.size()); ++k) {
      const double a = key(r, k);
      const double b = key(s, k);
      if (a < b - kTie) return true;
      if (a > b + kTie) return false;
    }
    return false;
  }

  // Brings label e into the basis; returns the label that leaves.
  int pivot(int e) {
    const int r = leaving_row(e);
    t.row(r) /= t(r, e);
    for (int i = 0; i < t.rows(); ++i) {
      if (i != r && t(i, e) != 0.0) t.row(i) -= t(i, e) * t.row(r);
    }
    const int leaving = basis[r];
    basis[r] = e;
    return leaving;
  }

  // Values of the variables with labels [first, first + count), 0 if nonbasic.
  Eigen::VectorXd values(int first, int count) const {
    Eigen::VectorXd v = Eigen::VectorXd::Zero(count);
    for (int r = 0; r < t.rows(); ++r) {
      if (basis[r] >= first && basis[r] < first + count) v[basis[r] - first] = t(r, rhs());
    }
    return v;
  }
};

// The constraints (c x d, row . v <= 1) in the columns of the d variables (labels
// variable_label0..), an identity in the columns of the c slacks (slack_label0..).
Tableau MakeTableau(const SmallMatrix& constraints, int variable_label0, int slack_label0) {
  const int c = static_cast<int>(constraints.rows());
  const int d = static_cast<int>(constraints.cols());
  Tableau tab;
  tab.t = TableauMatrix::Zero(c, c + d + 1);
  tab.t.block(0, variable_label0, c, d) = constraints;
  tab.t.block(0, slack_label0, c, c).setIdentity();
  tab.t.col(c + d).setOnes();
  for (int r = 0; r < c; ++r) tab.basis.push_back(slack_label0 + r);
  tab.initial = tab.basis;
  return tab;
}

// A vertex of {v >= 0, C v <= 1} with the labels of its tight constraints: variable
// k has label var_label0 + k, constraint row j has label row_label0 + j.
struct Vertex {
  SmallVector v;
  std::uint32_t labels = 0;
};

std::uint32_t TightLabels(const SmallMatrix& C, const SmallVector& v, int var_label0,
                          int row_label0) {
  std::uint32_t labels = 0;
  for (int k = 0; k < v.size(); ++k) {
    if (v[k] <= kFeasible) labels |= 1u << (var_label0 + k);
  }
  const SmallVector lhs = C * v;
  for (int j = 0; j < lhs.size(); ++j) {
    if (lhs[j] >= 1.0 - kFeasible) labels |= 1u << (row_label0 + j);
  }
  return labels;
}

// Solves the square system M z = 1 by Gaussian elimination with partial pivoting
// (M is overwritten); false if it is singular.
bool SolveOnes(SmallMatrix& M, SmallVector& z) {
  const int k = static_cast<int>(M.rows());
  SmallVector rhs = SmallVector::Ones(k);
  for (int col = 0; col < k; ++col) {
    int pivot = col;
    for (int r = col + 1; r < k; ++r) {
      if (std::abs(M(r, col)) > std::abs(M(pivot, col))) pivot = r;
    }
    if (std::abs(M(pivot, col)) < kSingular) return false;
    M.row(pivot).swap(M.row(col));
    std::swap(rhs[pivot], rhs[col]);
    for (int r = col + 1; r < k; ++r) {
      const double f = M(r, col) / M(col, col);
      M.row(r) -= f * M.row(col);
      rhs[r] -= f * rhs[col];
    }
  }
  z.resize(k);
  for (int r = k - 1; r >= 0; --r) {
    z[r] = (rhs[r] - M.row(r).tail(k - 1 - r).dot(z.tail(k - 1 - r))) / M(r, r);
  }
  return true;
}

// The point with support `support` where the rows in `rows` (as many) are tight:
// C[rows, support] v = 1, v = 0 off the support; false unless it is a feasible
// point of {v >= 0, C v <= 1}.
bool SolveVertex(const SmallMatrix& C, std::uint32_t support, std::uint32_t rows, SmallVector& v) {
  const int k = std::popcount(support);
  SmallMatrix M(k, k);
  for (int r = 0, i = 0; r < C.rows(); ++r) {
    if (!((rows >> r) & 1u)) continue;
    for (int c = 0, j = 0; c < C.cols(); ++c) {
      if ((support >> c) & 1u) M(i, j++) = C(r, c);
    }
    ++i;
  }
  SmallVector z;
  if (!SolveOnes(M, z)) return false;
  if (z.minCoeff() < -kFeasible) return false;
  v = SmallVector::Zero(C.cols());
  for (int c = 0, j = 0; c < C.cols(); ++c) {
    if ((support >> c) & 1u) v[c] = std::max(z[j++], 0.0);
  }
  return (C * v).maxCoeff() <= 1.0 + kFeasible;
}

// Next larger integer with the same number of set bits (Gosper's hack).
std::uint32_t NextSameBits(std::uint32_t x) {
  const std::uint32_t low = x & (~x + 1u);
  const std::uint32_t ripple = x + low;
  return ripple | (((x ^ ripple) >> 2) / low);
}

// Every vertex of {v >= 0, C v <= 1} except the origin, by support bitmask
// ascending, then tight-row bitmask ascending. A vertex is d independent tight
// constraints; the zero variables drop out, leaving a square system on the support.
std::vector<Vertex> Vertices(const SmallMatrix& C, int var_label0, int row_label0) {
  const int d = static_cast<int>(C.cols());
  const int c = static_cast<int>(C.rows());
  std::vector<Vertex> out;
  for (std::uint32_t support = 1; support < (1u << d); ++support) {
    const int k = std::popcount(support);
    if (k > c) continue;
    for (std::uint32_t rows = (1u << k) - 1u; rows < (1u << c); rows = NextSameBits(rows)) {
      SmallVector v;
      if (!SolveVertex(C, support, rows, v)) continue;
      const bool seen = std::any_of(out.begin(), out.end(), [&](const Vertex& w) {
        return (w.v - v).cwiseAbs().maxCoeff() <= kFeasible;
      });
      if (!seen) out.push_back({v, TightLabels(C, v, var_label0, row_label0)});
    }
  }
  return out;
}

}  // namespace

namespace {

BimatrixEquilibrium FollowPath(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                               const NormalisedGame& g, int initial_label) {
  LAMAS_CHECK(initial_label >= 0 && initial_label < g.m + g.n, "Lemke-Howson label out of range");
  // P: x (labels 0..m-1) with slacks r of B'x <= 1 (labels m..); Q: y (labels m..)
  // with slacks s of Ay <= 1 (labels 0..m-1).
  Tableau p = MakeTableau(g.bt, 0, g.m);
  Tableau q = MakeTableau(g.a, g.m, 0);
  int entering = initial_label;
  bool in_p = initial_label < g.m;  // x_k lives in P, y_j in Q
  for (int pivots = 0;; ++pivots) {
    LAMAS_CHECK(pivots < kMaxPivots, "Lemke-Howson did not terminate");
    const int leaving = (in_p ? p : q).pivot(entering);
    if (leaving == initial_label) break;
    entering = leaving;  // the duplicate label: its complement enters the other tableau
    in_p = !in_p;
  }
  return MakeEquilibrium(A, B, p.values(0, g.m), q.values(g.m, g.n));
}

void AppendEnumerated(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const NormalisedGame& g,
                      std::vector<BimatrixEquilibrium>& out) {
  const std::uint32_t all = (1u << (g.m + g.n)) - 1u;
  const std::vector<Vertex> xs = Vertices(g.bt, 0, g.m);
  const std::vector<Vertex> ys = Vertices(g.a, g.m, 0);
  for (const Vertex& x : xs) {
    for (const Vertex& y : ys) {
      if ((x.labels | y.labels) != all) continue;
      AppendIfNew(out, MakeEquilibrium(A, B, x.v, y.v));
    }
  }
}

}  // namespace

BimatrixEquilibrium LemkeHowson(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                int initial_label) {
  return FollowPath(A, B, Normalise(A, B), initial_label);
}

std::vector<BimatrixEquilibrium> SupportEnumeration(const Eigen::MatrixXd& A,
                                                    const Eigen::MatrixXd& B) {
  std::vector<BimatrixEquilibrium> out;
  AppendEnumerated(A, B, Normalise(A, B), out);
  return out;
}

std::vector<BimatrixEquilibrium> AllEquilibria(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B) {
  const NormalisedGame g = Normalise(A, B);
  std::vector<BimatrixEquilibrium> all;
  for (int k = 0; k < g.m + g.n; ++k) AppendIfNew(all, FollowPath(A, B, g, k));
  AppendEnumerated(A, B, g, all);
  return all;
}

BimatrixEquilibrium EquilibriumAt(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                  std::size_t index) {
  const NormalisedGame g = Normalise(A, B);
  std::vector<BimatrixEquilibrium> found;
  for (int k = 0; k < g.m + g.n && found.size() <= index; ++k) {
    AppendIfNew(found, FollowPath(A, B, g, k));
  }
  if (found.size() <= index) AppendEnumerated(A, B, g, found);
  return found[std::min(index, found.size() - 1)];
}

double MaxDeviationGain(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                        const Eigen::VectorXd& x, const Eigen::VectorXd& y) {
  const double row_gain = (A * y).maxCoeff() - x.dot(A * y);
  const double column_gain = (B.transpose() * x).maxCoeff() - x.dot(B * y);
  return std::max(row_gain, column_gain);
}

}  // namespace lamas
