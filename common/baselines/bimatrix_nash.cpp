#include "common/baselines/bimatrix_nash.hpp"

#include <algorithm>
#include <cstdint>
#include <numeric>

#include "common/core/error.hpp"

namespace lamas {
namespace {

// On the normalised [1, 2] payoff scale.
constexpr double kPivotEpsilon = 1e-12;  // smallest usable pivot element
constexpr double kTie = 1e-12;           // lexicographic ratio components this close are equal
constexpr double kFeasible = 1e-9;       // slack allowed on a polytope constraint
constexpr int kMaxPivots = 10000;
constexpr int kMaxActions = 16;

// Heap-free storage for the vertex solves, the hot loop of SupportEnumeration.
using SmallMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxActions, kMaxActions>;
using SmallVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxActions, 1>;

void CheckGame(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B) {
  LAMAS_CHECK(A.rows() > 0 && A.cols() > 0, "empty bimatrix game");
  LAMAS_CHECK(A.rows() == B.rows() && A.cols() == B.cols(), "A and B differ in shape");
  LAMAS_CHECK(A.rows() <= kMaxActions && A.cols() <= kMaxActions, "bimatrix game too large");
  LAMAS_CHECK(A.allFinite() && B.allFinite(), "non-finite payoff");
}

// A positive affine image in [1, 2]: same equilibria, bounded polytopes.
Eigen::MatrixXd Normalised(const Eigen::MatrixXd& M) {
  const double lo = M.minCoeff();
  const double range = M.maxCoeff() - lo;
  if (range <= 0.0) return Eigen::MatrixXd::Ones(M.rows(), M.cols());
  return ((M.array() - lo) / range + 1.0).matrix();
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
  Eigen::MatrixXd t;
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

// Rows `constraints` (c x d, each row . v <= 1) stacked with identity columns for
// the slacks, whose labels are `slack_labels`; the other labels are the d variables.
Tableau MakeTableau(const Eigen::MatrixXd& constraints, int variable_label0, int slack_label0) {
  const int c = static_cast<int>(constraints.rows());
  const int d = static_cast<int>(constraints.cols());
  Tableau tab;
  tab.t = Eigen::MatrixXd::Zero(c, c + d + 1);
  tab.t.block(0, variable_label0, c, d) = constraints;
  tab.t.block(0, slack_label0, c, c) = Eigen::MatrixXd::Identity(c, c);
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

// Solves the d tight constraints in `chosen` (indices < d: v_k = 0, else row k - d of
// C at 1); false if they do not meet in one feasible non-origin point.
bool SolveVertex(const SmallMatrix& C, const std::vector<int>& chosen, SmallVector& v) {
  const int d = static_cast<int>(C.cols());
  SmallMatrix M = SmallMatrix::Zero(d, d);
  SmallVector h = SmallVector::Zero(d);
  for (int i = 0; i < d; ++i) {
    if (chosen[i] < d) {
      M(i, chosen[i]) = 1.0;
    } else {
      M.row(i) = C.row(chosen[i] - d);
      h[i] = 1.0;
    }
  }
  const Eigen::FullPivLU<SmallMatrix> lu(M);
  if (lu.rank() < d) return false;
  v = lu.solve(h);
  if (v.minCoeff() < -kFeasible || (C * v).maxCoeff() > 1.0 + kFeasible) return false;
  v = v.cwiseMax(0.0);
  return v.sum() > kFeasible;
}

// Every vertex except the origin, in lexicographic order of the tight sets tried.
std::vector<Vertex> Vertices(const SmallMatrix& C, int var_label0, int row_label0) {
  const int d = static_cast<int>(C.cols());
  const int total = d + static_cast<int>(C.rows());
  std::vector<int> chosen(d);
  std::iota(chosen.begin(), chosen.end(), 0);
  std::vector<Vertex> out;
  while (true) {
    SmallVector v;
    if (SolveVertex(C, chosen, v)) {
      const bool seen = std::any_of(out.begin(), out.end(), [&](const Vertex& w) {
        return (w.v - v).cwiseAbs().maxCoeff() <= kFeasible;
      });
      if (!seen) out.push_back({v, TightLabels(C, v, var_label0, row_label0)});
    }
    int i = d - 1;  // next d-combination of 0..total-1 in lexicographic order
    while (i >= 0 && chosen[i] == total - d + i) --i;
    if (i < 0) return out;
    ++chosen[i];
    for (int k = i + 1; k < d; ++k) chosen[k] = chosen[k - 1] + 1;
  }
}

}  // namespace

BimatrixEquilibrium LemkeHowson(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                int initial_label) {
  CheckGame(A, B);
  const int m = static_cast<int>(A.rows());
  const int n = static_cast<int>(A.cols());
  LAMAS_CHECK(initial_label >= 0 && initial_label < m + n, "Lemke-Howson label out of range");
  // P: x (labels 0..m-1) with slacks r of B'x <= 1 (labels m..); Q: y (labels m..)
  // with slacks s of Ay <= 1 (labels 0..m-1).
  Tableau p = MakeTableau(Normalised(B).transpose(), 0, m);
  Tableau q = MakeTableau(Normalised(A), m, 0);
  int entering = initial_label;
  bool in_p = initial_label < m;  // x_k lives in P, y_j in Q
  for (int pivots = 0;; ++pivots) {
    LAMAS_CHECK(pivots < kMaxPivots, "Lemke-Howson did not terminate");
    const int leaving = (in_p ? p : q).pivot(entering);
    if (leaving == initial_label) break;
    entering = leaving;  // the duplicate label: its complement enters the other tableau
    in_p = !in_p;
  }
  return MakeEquilibrium(A, B, p.values(0, m), q.values(m, n));
}

std::vector<BimatrixEquilibrium> SupportEnumeration(const Eigen::MatrixXd& A,
                                                    const Eigen::MatrixXd& B) {
  CheckGame(A, B);
  const int m = static_cast<int>(A.rows());
  const int n = static_cast<int>(A.cols());
  const std::uint32_t all = (1u << (m + n)) - 1u;
  const std::vector<Vertex> xs = Vertices(SmallMatrix(Normalised(B).transpose()), 0, m);
  const std::vector<Vertex> ys = Vertices(SmallMatrix(Normalised(A)), m, 0);
  std::vector<BimatrixEquilibrium> out;
  for (const Vertex& x : xs) {
    for (const Vertex& y : ys) {
      if ((x.labels | y.labels) == all) AppendIfNew(out, MakeEquilibrium(A, B, Eigen::VectorXd(x.v), Eigen::VectorXd(y.v)));
    }
  }
  return out;
}

std::vector<BimatrixEquilibrium> AllEquilibria(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B) {
  std::vector<BimatrixEquilibrium> all;
  const int labels = static_cast<int>(A.rows() + A.cols());
  for (int k = 0; k < labels; ++k) AppendIfNew(all, LemkeHowson(A, B, k));
  for (const BimatrixEquilibrium& e : SupportEnumeration(A, B)) AppendIfNew(all, e);
  return all;
}

double MaxDeviationGain(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                        const Eigen::VectorXd& x, const Eigen::VectorXd& y) {
  const double row_gain = (A * y).maxCoeff() - x.dot(A * y);
  const double column_gain = (B.transpose() * x).maxCoeff() - x.dot(B * y);
  return std::max(row_gain, column_gain);
}

}  // namespace lamas
