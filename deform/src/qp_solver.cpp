// Box-constrained convex QP: primal-dual active set (semismooth Newton) with an interior-point
// fallback, on one reused sparse Cholesky analysis.
//
// Notation
//   A        n by n symmetric positive definite (for BBW: Q restricted to the free vertices)
//   c        n linear term (for BBW: Q_fb * bc, the fixed handle values' coupling)
//   lo, hi   n bounds (lo_i may be -inf, hi_i +inf); the problem is
//                min 1/2 x'Ax + c'x   s.t.  lo <= x <= hi
//   g        A x + c, the gradient; at a solution g_i = 0 where lo_i < x_i < hi_i, g_i >= 0 where
//            x_i = lo_i (the multiplier of the lower bound), g_i <= 0 where x_i = hi_i
//   S_lo,S_hi the active sets (variables held at lo / hi), I the rest (inactive)
//   A_S      A with the rows and columns of S replaced by those of the identity, kept as an
//            LDL' factor (AMD ordering chosen once per matrix) that CHOLMOD updates by row
//            deletions/additions when S changes, instead of refactorizing
//   s_i      sum_j |A_ij| * max(||x||_inf, 1) + |c_i|, the size of the terms that form g_i
//            (per row: one scale for all rows, ||A||_inf, hid wrong gradients in rows of small
//            entries when a few rows, from sliver tets, had huge ones)
//   KKT residual  max_i of the bound violation max(0, lo_i - x_i, x_i - hi_i) and the natural
//            residual |x_i - clip(x_i - g_i / s_i, lo_i, hi_i)|, which is 0 exactly when
//            stationarity, dual feasibility and complementarity hold (it is |g_i|/s_i on a
//            free variable and min(distance to the bound, |g_i|/s_i) next to a bound)
//   settle   1e-2: PDAS makes no change smaller than settle * tolerance (a violation of the
//            bound, a multiplier of the wrong sign relative to s_i); the result is clipped
//            onto the box and its KKT residual checked
//
// Algorithm
//   1. Primal-dual active set (Hintermueller, Ito, Kunisch 2002: a semismooth Newton method on
//      the complementarity function), started from the warm start x0 (for BBW the
//      unconstrained biharmonic solution, shared by all handles). Each step solves the
//      equality-constrained problem
//          A_S x = r,  r_I = -c_I - A_IS x_S,  x_S = bound (exactly)
//      then sets  S_lo = {i in I: x_i < lo_i} u {i in S_lo: g_i > 0},  likewise S_hi, releasing
//      every variable whose multiplier has the wrong sign. Additions are limited twice: only
//      violations of at least addFraction times the largest one, and only the `cap` largest,
//      where cap starts at addCap (4), doubles after a step that released at most a quarter of
//      the previous step's additions and halves (not below addCap) after one that released
//      more; changes below settle * tol are not made. The first active set is what the first
//      step from the empty set would add. When the sets repeat, x satisfies KKT up to the linear
//      solve's rounding and holds the bounds exactly.
//      Cost model (spot, n = 4,454, nnz(L) = 670,000): a fresh factorization 70 ms, a solve
//      with the factor and two products with A 1 ms, one row addition/deletion 0.2 ms. So every
//      variable that joins an active set and is released again costs two updates, and a step is
//      worth only five of them: the cap trades more, cheaper steps (88 on spot instead of 87)
//      for far fewer wasted updates (607 instead of 3,009). One thread, weights only: spot
//      1.16 -> 0.43 s, tyra 3.10 -> 1.40 s, bunny 6.64 -> 2.53 s against no cap (--qp-cap 0;
//      the unconstrained solution's negative region is 7 times spot's final active set).
//      libigl's active set refactorizes every step.
//   2. PDAS is not guaranteed to converge for A that is not an M-matrix (Q is not) and can cycle.
//      Every active set visited is remembered; on a repeat (a cycle) or after maxIterations/2
//      steps, the solver switches to a Mehrotra predictor-corrector primal-dual interior point
//      method on the same analysis (the Newton matrix is A + Z_lo/S_lo + Z_hi/S_hi, a diagonal
//      change), which converges from any interior start. It stops when its iterate passes the
//      KKT test with margin (settle * tol); otherwise (barrier exhausted in floating point) the
//      best iterate is polished: the active sets read from it ({(x - lo) * s < z_lo}, likewise
//      hi) restart plain PDAS. BoxQPOptions::interiorPointFirst takes this path from the start
//      (an independent route to the minimizer, for checking uniqueness).
//   3. The result is accepted only if its KKT residual is within the tolerance; otherwise the
//      result says so (ok = false, message) and x holds the best point found.
#include "qp_solver.h"

#include <cholmod.h>

#include <Eigen/CholmodSupport>
#include <Eigen/OrderingMethods>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <limits>
#include <set>
#include <sstream>
#include <vector>

namespace deform {

using SpMat = Eigen::SparseMatrix<double>;

// ---------------- SparseCholesky ----------------

struct SparseCholesky::Impl {
  Eigen::CholmodSupernodalLLT<SpMat, Eigen::Lower> llt;
  bool analyzed = false;
};

SparseCholesky::SparseCholesky() : impl_(new Impl) {}
SparseCholesky::~SparseCholesky() = default;

bool SparseCholesky::analyze(const SpMat& A) {
  impl_->llt.analyzePattern(A);
  impl_->analyzed = impl_->llt.info() == Eigen::Success;
  return impl_->analyzed;
}

bool SparseCholesky::factorize(const SpMat& A) {
  if (!impl_->analyzed && !analyze(A)) return false;
  impl_->llt.factorize(A);
  return impl_->llt.info() == Eigen::Success;
}

Eigen::VectorXd SparseCholesky::solve(const Eigen::VectorXd& b) const {
  return impl_->llt.solve(b);
}

Eigen::MatrixXd SparseCholesky::solve(const Eigen::MatrixXd& B) const {
  return impl_->llt.solve(B);
}

// ---------------- ActiveSetFactor ----------------
//
// LDL' factorization of A_S (A with the rows/columns of the active set S replaced by those of the
// identity), kept up to date across active-set changes with CHOLMOD's row deletion and row
// addition (each a rank-2 modification of the factor) instead of refactorizing. Works in a
// fill-reducing permuted numbering chosen once per matrix (AMD), so CHOLMOD itself runs with
// the natural ordering and row k of the factor is row k of the permuted matrix.

class ActiveSetFactor {
 public:
  explicit ActiveSetFactor(const SpMat& Ap) : Ap_(Ap) {
    cholmod_start(&cm_);
    cm_.supernodal = CHOLMOD_SIMPLICIAL;
    cm_.final_ll = 0;
    cm_.nmethods = 1;
    cm_.method[0].ordering = CHOLMOD_NATURAL;
    cm_.postorder = 0;
    cm_.print = 0;
  }
  ~ActiveSetFactor() {
    if (L_) cholmod_free_factor(&L_, &cm_);
    cholmod_finish(&cm_);
  }
  ActiveSetFactor(const ActiveSetFactor&) = delete;
  ActiveSetFactor& operator=(const ActiveSetFactor&) = delete;

  /// Fresh factorization of A_S for state (0 free, nonzero active).
  bool build(const std::vector<signed char>& state) {
    const int n = static_cast<int>(Ap_.rows());
    colp_.assign(n + 1, 0);
    rowi_.clear();
    vals_.clear();
    for (int j = 0; j < n; ++j) {
      if (state[j]) {
        rowi_.push_back(j);
        vals_.push_back(1.0);
      } else {
        for (SpMat::InnerIterator it(Ap_, j); it; ++it) {
          const int i = static_cast<int>(it.row());
          if (i < j || state[i]) continue;
          rowi_.push_back(i);
          vals_.push_back(it.value());
        }
      }
      colp_[j + 1] = static_cast<int>(rowi_.size());
    }
    cholmod_sparse S = view(n, n, -1);
    if (L_) cholmod_free_factor(&L_, &cm_);
    L_ = cholmod_analyze(&S, &cm_);
    if (!L_) return false;
    if (!cholmod_factorize(&S, L_, &cm_)) return false;
    return cm_.status == CHOLMOD_OK;
  }

  /// Starts from a copy of another factor of the same matrix (all variables free).
  bool copyFrom(const ActiveSetFactor& base) {
    const cholmod_factor* B = base.L_;
    if (L_ && B && !L_->is_super && !B->is_super && L_->n == B->n && L_->nzmax >= B->nzmax &&
        L_->xtype == B->xtype && L_->itype == CHOLMOD_INT && B->itype == CHOLMOD_INT) {
      // Overwrite in place, keeping this factor's storage (at least as large: row additions
      // move grown columns to the end of it). A fresh cholmod_copy_factor means new pages and
      // then reallocations as the columns grow again: on spot that was 24 ms per copy and half
      // of the update time.
      const std::size_t n = B->n, nz = B->nzmax;
      std::memcpy(L_->p, B->p, (n + 1) * sizeof(int));
      std::memcpy(L_->i, B->i, nz * sizeof(int));
      std::memcpy(L_->x, B->x, nz * sizeof(double));
      std::memcpy(L_->nz, B->nz, n * sizeof(int));
      std::memcpy(L_->next, B->next, (n + 2) * sizeof(int));
      std::memcpy(L_->prev, B->prev, (n + 2) * sizeof(int));
      std::memcpy(L_->Perm, B->Perm, n * sizeof(int));
      std::memcpy(L_->ColCount, B->ColCount, n * sizeof(int));
      L_->minor = B->minor;
      L_->ordering = B->ordering;
      L_->is_ll = B->is_ll;
      L_->is_monotonic = B->is_monotonic;
      return true;
    }
    if (L_) cholmod_free_factor(&L_, &cm_);
    L_ = cholmod_copy_factor(base.L_, &cm_);
    return L_ != nullptr && cm_.status == CHOLMOD_OK;
  }

  /// Variable k becomes active (its row/column of the factor become the identity's).
  bool activate(int k) { return cholmod_rowdel(k, nullptr, L_, &cm_) && cm_.status == CHOLMOD_OK; }

  /// Variable k becomes free; state[k] must already be 0 (rows with state != 0 are skipped).
  bool release(int k, const std::vector<signed char>& state) {
    colp_.assign(2, 0);
    rowi_.clear();
    vals_.clear();
    for (SpMat::InnerIterator it(Ap_, k); it; ++it) {
      const int i = static_cast<int>(it.row());
      if (state[i]) continue;
      rowi_.push_back(i);
      vals_.push_back(it.value());
    }
    colp_[1] = static_cast<int>(rowi_.size());
    cholmod_sparse R = view(static_cast<int>(Ap_.rows()), 1, 0);
    return cholmod_rowadd(k, &R, L_, &cm_) && cm_.status == CHOLMOD_OK;
  }

  bool solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) {
    cholmod_dense B;
    B.nrow = b.size();
    B.ncol = 1;
    B.nzmax = b.size();
    B.d = b.size();
    B.x = const_cast<double*>(b.data());
    B.z = nullptr;
    B.xtype = CHOLMOD_REAL;
    B.dtype = CHOLMOD_DOUBLE;
    cholmod_dense* X = cholmod_solve(CHOLMOD_A, L_, &B, &cm_);
    if (!X) return false;
    x = Eigen::Map<Eigen::VectorXd>(static_cast<double*>(X->x), b.size());
    cholmod_free_dense(&X, &cm_);
    return x.allFinite();
  }

 private:
  cholmod_sparse view(int nrow, int ncol, int stype) {
    cholmod_sparse S;
    std::memset(&S, 0, sizeof(S));
    S.nrow = nrow;
    S.ncol = ncol;
    S.nzmax = rowi_.size();
    S.p = colp_.data();
    S.i = rowi_.data();
    S.x = vals_.data();
    S.stype = stype;
    S.itype = CHOLMOD_INT;
    S.xtype = CHOLMOD_REAL;
    S.dtype = CHOLMOD_DOUBLE;
    S.sorted = 1;
    S.packed = 1;
    return S;
  }

  const SpMat& Ap_;
  cholmod_common cm_;
  cholmod_factor* L_ = nullptr;
  std::vector<int> colp_, rowi_;
  std::vector<double> vals_;
};

// ---------------- KKT residual ----------------

namespace {

// The scale of g_i = (A x + c)_i for a relative residual, per row:
//   s_i = sum_j |A_ij| * max(||x||_inf, 1) + |c_i|,
// which bounds the terms that form g_i and so the rounding error of any computed g_i. A single
// scale for all rows (||A||_inf) lets a row of small entries carry a gradient that is wrong by
// orders of magnitude (and a multiplier of the wrong sign) unnoticed when a few rows (sliver
// tets) have huge entries; per row, the residual is what a Jacobi-scaled problem would show.
Eigen::VectorXd rowAbsSums(const SpMat& A) {
  Eigen::VectorXd rowsum = Eigen::VectorXd::Zero(A.rows());
  for (int k = 0; k < A.outerSize(); ++k)
    for (SpMat::InnerIterator it(A, k); it; ++it) rowsum(it.row()) += std::abs(it.value());
  return rowsum;
}

void rowScales(const Eigen::VectorXd& rowAbs, const Eigen::VectorXd& c, const Eigen::VectorXd& x,
               Eigen::VectorXd& s) {
  const double xn = std::max(x.size() ? x.lpNorm<Eigen::Infinity>() : 0.0, 1.0);
  s.resize(rowAbs.size());
  for (Eigen::Index i = 0; i < s.size(); ++i) {
    const double v = rowAbs(i) * xn + std::abs(c(i));
    s(i) = v > 0.0 ? v : 1.0;
  }
}

double residualWithGradient(const Eigen::VectorXd& g, const Eigen::VectorXd& scale,
                            const Eigen::VectorXd& lo, const Eigen::VectorXd& hi,
                            const Eigen::VectorXd& x) {
  double r = 0.0;
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    const double l = lo(i), h = hi(i), xi = x(i);
    const double viol =
        std::max({0.0, l - xi, xi - h}) /
        std::max({1.0, std::abs(l) * std::isfinite(l), std::abs(h) * std::isfinite(h)});
    const double step = std::min(std::max(xi - g(i) / scale(i), l), h);
    r = std::max({r, viol, std::abs(xi - step)});
  }
  return r;
}

// How far x lies below lo (negative: above it), relative to max(1, |lo|); likewise above hi.
double belowLo(double x, double lo) {
  return std::isfinite(lo) ? (lo - x) / std::max(1.0, std::abs(lo)) : -HUGE_VAL;
}
double aboveHi(double x, double hi) {
  return std::isfinite(hi) ? (x - hi) / std::max(1.0, std::abs(hi)) : -HUGE_VAL;
}

// The bound a free variable would join when its violation exceeds eps: -1 (lo), +1 (hi), 0.
signed char violatedBound(double x, double lo, double hi, double eps) {
  return belowLo(x, lo) > eps ? -1 : aboveHi(x, hi) > eps ? 1 : 0;
}

// The violation a free variable needs to join an active set in one PDAS step: at least `frac`
// of the largest violation, at least `floor`, and, when `cap` > 0, among the `cap` largest.
// `viol` is scratch space.
double additionThreshold(const Eigen::VectorXd& x, const std::vector<signed char>& state,
                         const Eigen::VectorXd& lo, const Eigen::VectorXd& hi, double frac, int cap,
                         double floor, std::vector<double>& viol) {
  viol.clear();  // the free variables' violations above `floor`
  double maxViol = 0.0;
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    if (state[i] != 0) continue;
    const double v = std::max(belowLo(x(i), lo(i)), aboveHi(x(i), hi(i)));
    if (v <= floor) continue;
    viol.push_back(v);
    maxViol = std::max(maxViol, v);
  }
  double eps = std::max(floor, frac * maxViol);
  if (cap <= 0 || viol.size() <= static_cast<std::size_t>(cap)) return eps;
  viol.erase(std::remove_if(viol.begin(), viol.end(), [&](double v) { return v <= eps; }),
             viol.end());
  if (viol.size() > static_cast<std::size_t>(cap)) {
    std::nth_element(viol.begin(), viol.begin() + (cap - 1), viol.end(), std::greater<double>());
    eps = std::nextafter(viol[cap - 1], 0.0);  // the cap-th largest still joins
  }
  return eps;
}

}  // namespace

double kktResidual(const SpMat& A, const Eigen::VectorXd& c, const Eigen::VectorXd& lo,
                   const Eigen::VectorXd& hi, const Eigen::VectorXd& x) {
  const Eigen::VectorXd g = A * x + c;
  Eigen::VectorXd scale;
  rowScales(rowAbsSums(A), c, x, scale);
  return residualWithGradient(g, scale, lo, hi, x);
}

// ---------------- BoxQPSolver ----------------

struct BoxQPShared::Impl {
  const SpMat& A;
  Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> perm;  // old index -> new
  SpMat Ap;  // perm * A * perm', full symmetric
  std::unique_ptr<ActiveSetFactor> base;
  bool ok = false;

  explicit Impl(const SpMat& a) : A(a) {
    Eigen::AMDOrdering<int> amd;
    Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> pinv;
    amd(a, pinv);
    perm = pinv.inverse();
    Ap = a.twistedBy(perm);
    Ap.makeCompressed();
    base.reset(new ActiveSetFactor(Ap));
    ok = base->build(std::vector<signed char>(a.rows(), 0));
  }
};

BoxQPShared::BoxQPShared(const SpMat& A) : impl_(new Impl(A)) {}
BoxQPShared::~BoxQPShared() = default;
bool BoxQPShared::ok() const { return impl_->ok; }

Eigen::MatrixXd BoxQPShared::solve(const Eigen::MatrixXd& B) {
  Eigen::MatrixXd X(B.rows(), B.cols());
  Eigen::VectorXd x;
  for (Eigen::Index j = 0; j < B.cols(); ++j) {
    const Eigen::VectorXd b = impl_->perm * B.col(j);
    if (!impl_->ok || !impl_->base->solve(b, x))
      x = Eigen::VectorXd::Constant(B.rows(), std::numeric_limits<double>::quiet_NaN());
    X.col(j) = impl_->perm.inverse() * x;
  }
  return X;
}

struct BoxQPSolver::Impl {
  const SpMat& A;             // full symmetric
  SpMat work;                 // lower triangle of A; values rewritten per step
  Eigen::VectorXd lowValues;  // A's lower-triangle values
  Eigen::VectorXd diag;
  std::vector<Eigen::Index> diagPos;  // position of (j, j) in work's value array
  Eigen::VectorXd rowAbs, rowAbsP;    // sum_j |A_ij|, in A's and in the permuted numbering
  SparseCholesky chol;                // interior point steps
  bool analyzed = false;
  BoxQPShared::Impl& sh;
  const Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int>& perm;
  const SpMat& Ap;
  ActiveSetFactor factor;
  int updateLimit = 0;  // more active-set changes than this: refactorize
  int copyLimit = 0;    // at most this many active: start from the shared factor
  double tBuild = 0, tUpdate = 0;
  double settle = 1e-2;  // changes below settle * tolerance are not made (see pdas)

  explicit Impl(BoxQPShared& shared)
      : A(shared.impl_->A), sh(*shared.impl_), perm(sh.perm), Ap(sh.Ap), factor(Ap) {
    const SpMat& a = A;
    updateLimit = std::max<int>(50, static_cast<int>(a.rows() / 20));
    copyLimit = std::max<int>(50, static_cast<int>(a.rows() / 8));
    work = A.triangularView<Eigen::Lower>();
    work.makeCompressed();
    const Eigen::Index n = A.rows();
    lowValues = Eigen::Map<const Eigen::VectorXd>(work.valuePtr(), work.nonZeros());
    diag = Eigen::VectorXd::Zero(n);
    diagPos.assign(n, -1);
    for (Eigen::Index j = 0; j < n; ++j)
      for (Eigen::Index p = work.outerIndexPtr()[j]; p < work.outerIndexPtr()[j + 1]; ++p)
        if (work.innerIndexPtr()[p] == j) {
          diagPos[j] = p;
          diag(j) = work.valuePtr()[p];
        }
    rowAbs = rowAbsSums(A);
    rowAbsP = perm * rowAbs;
  }

  bool ensureAnalyzed() {
    if (!analyzed) analyzed = chol.analyze(work);
    return analyzed;
  }

  /// Per-row gradient scales (see rowScales) in A's numbering.
  Eigen::VectorXd scales(const Eigen::VectorXd& c, const Eigen::VectorXd& x) const {
    Eigen::VectorXd sc;
    rowScales(rowAbs, c, x, sc);
    return sc;
  }

  bool factorDiagonal(const Eigen::VectorXd& d) {
    std::copy(lowValues.data(), lowValues.data() + lowValues.size(), work.valuePtr());
    for (Eigen::Index j = 0; j < d.size(); ++j) work.valuePtr()[diagPos[j]] += d(j);
    return ensureAnalyzed() && chol.factorize(work);
  }

  // One PDAS run from `state` (0 free, -1 at lo, +1 at hi; original numbering). Returns 1 when
  // the sets repeat (converged), 0 when they cycle or the step budget is spent, -1 on failure.
  int pdas(const Eigen::VectorXd& c, const Eigen::VectorXd& lo, const Eigen::VectorXd& hi,
           std::vector<signed char>& state, Eigen::VectorXd& x, int maxSteps, int& steps,
           double tol, double frac, int firstCap, std::string& why) {
    const Eigen::Index n = x.size();
    const Eigen::VectorXd cp = perm * c, lop = perm * lo, hip = perm * hi;
    std::vector<signed char> sp(n);
    for (Eigen::Index i = 0; i < n; ++i) sp[perm.indices()(i)] = state[i];
    std::set<std::size_t> seen;
    auto signature = [&]() {
      std::size_t h = 1469598103934665603ull;
      for (Eigen::Index i = 0; i < n; ++i)
        if (sp[i]) h = (h ^ (std::size_t(i) * 2 + (sp[i] > 0))) * 1099511628211ull;
      return h;
    };
    Eigen::VectorXd xs(n), r(n), g(n), xp(n), sc(n);
    std::vector<int> toActive, toFree;
    std::vector<double> viol;
    int cap = firstCap;         // at most this many additions per step (0: no limit)
    std::size_t lastAdded = 0;  // additions of the previous step
    bool fresh = true;          // factor must be built from sp
    int rc = 0;
    for (;;) {
      if (!seen.insert(signature()).second) {
        why = "active set cycled";
        rc = 0;
        break;
      }
      if (steps >= maxSteps) {
        why = "active set did not settle";
        rc = 0;
        break;
      }
      ++steps;
      if (fresh) {
        const auto tb = std::chrono::steady_clock::now();
        // few active variables: copy the shared factor of A and delete their rows; many: a
        // fresh factorization of A_S is cheaper
        std::vector<int> act;
        for (Eigen::Index i = 0; i < n; ++i)
          if (sp[i]) act.push_back(static_cast<int>(i));
        bool built = false;
        if (sh.ok && act.size() <= static_cast<std::size_t>(copyLimit)) {
          built = factor.copyFrom(*sh.base);
          for (int k : act) built = built && factor.activate(k);
        }
        if (!built) built = factor.build(sp);
        tBuild += std::chrono::duration<double>(std::chrono::steady_clock::now() - tb).count();
        if (!built) {
          why = "factorization failed (matrix not positive definite)";
          rc = -1;
          break;
        }
        fresh = false;
      }
      for (Eigen::Index i = 0; i < n; ++i) xs(i) = sp[i] < 0 ? lop(i) : sp[i] > 0 ? hip(i) : 0.0;
      r.noalias() = -(Ap * xs);
      r -= cp;
      for (Eigen::Index i = 0; i < n; ++i)
        if (sp[i]) r(i) = xs(i);
      if (!factor.solve(r, xp)) {
        why = "solve failed";
        rc = -1;
        break;
      }
      for (Eigen::Index i = 0; i < n; ++i)
        if (sp[i]) xp(i) = xs(i);
      g.noalias() = Ap * xp;
      g += cp;
      rowScales(rowAbsP, cp, xp, sc);
      // Thresholds: a hundredth of the tolerance, per row (g relative to sc(i), x relative to
      // its bound). Below it a change would not move the KKT residual, only chase rounding:
      // far from the handle the weight is 0 with a zero multiplier (degenerate), and there a
      // free variable's computed value is +-rounding, which would otherwise be added and
      // released a few at a time for dozens of steps.
      const double epsg = settle * tol;  // times sc(i)
      // damped and capped additions (see additionThreshold)
      const double epsx = additionThreshold(xp, sp, lop, hip, frac, cap, settle * tol, viol);
      toActive.clear();
      toFree.clear();
      bool switched = false;
      for (Eigen::Index i = 0; i < n; ++i) {
        signed char s = sp[i];
        if (s == 0) {
          s = violatedBound(xp(i), lop(i), hip(i), epsx);
        } else if (s < 0 && g(i) < -epsg * sc(i)) {
          s = 0;
        } else if (s > 0 && g(i) > epsg * sc(i)) {
          s = 0;
        }
        if (s == sp[i]) continue;
        if (sp[i] == 0)
          toActive.push_back(static_cast<int>(i));
        else if (s == 0)
          toFree.push_back(static_cast<int>(i));
        else
          switched = true;
        sp[i] = s;
      }
      if (std::getenv("SCADFORM_QP_TRACE")) {
        std::size_t act = 0;
        for (Eigen::Index i = 0; i < n; ++i) act += sp[i] != 0;
        std::fprintf(stderr, "pdas step %d: active %zu, +%zu -%zu, %s\n", steps, act,
                     toActive.size(), toFree.size(), fresh ? "fresh" : "updated");
      }
      if (toActive.empty() && toFree.empty() && !switched) {
        rc = 1;
        break;
      }
      // The cap doubles while the additions hold (a step releases at most a quarter of the
      // previous step's), and halves when they do not.
      if (firstCap > 0) {
        const int added = static_cast<int>(toActive.size());
        cap = toFree.size() * 4 <= lastAdded ? std::max(firstCap, 2 * added)
                                             : std::max(firstCap, added / 2);
        lastAdded = toActive.size();
      }
      // few changes: modify the factor; many: refactorize (cheaper than thousands of updates)
      const std::size_t changes = toActive.size() + toFree.size();
      if (changes > static_cast<std::size_t>(updateLimit)) {
        fresh = true;
        continue;
      }
      bool okUpdate = true;
      const auto tu = std::chrono::steady_clock::now();
      for (int k : toActive) okUpdate = okUpdate && factor.activate(k);
      for (int k : toFree) sp[k] = 1;  // still identity rows in the factor
      for (int k : toFree) {
        sp[k] = 0;
        okUpdate = okUpdate && factor.release(k, sp);
      }
      tUpdate += std::chrono::duration<double>(std::chrono::steady_clock::now() - tu).count();
      if (!okUpdate) fresh = true;
    }
    // free variables within settle * tol outside the box go onto it
    x = perm.inverse() * Eigen::VectorXd(xp.cwiseMax(lop).cwiseMin(hip));
    for (Eigen::Index i = 0; i < n; ++i) state[i] = sp[perm.indices()(i)];
    if (std::getenv("SCADFORM_QP_TRACE"))
      std::fprintf(stderr, "pdas: build %.3fs, updates %.3fs\n", tBuild, tUpdate);
    return rc;
  }

  // Mehrotra predictor-corrector interior point. When the barrier is exhausted in floating point
  // (or the budget spent) it leaves the best iterate in x for the caller's polish.
  void ipm(const Eigen::VectorXd& c, const Eigen::VectorXd& lo, const Eigen::VectorXd& hi,
           Eigen::VectorXd& x, Eigen::VectorXd& zl, Eigen::VectorXd& zu, int maxSteps, int& steps,
           double tol, std::string& why) {
    const Eigen::Index n = x.size();
    Eigen::Array<bool, Eigen::Dynamic, 1> hasL(n), hasU(n);
    for (Eigen::Index i = 0; i < n; ++i) {
      hasL(i) = std::isfinite(lo(i));
      hasU(i) = std::isfinite(hi(i));
    }
    int m = 0;
    for (Eigen::Index i = 0; i < n; ++i) m += hasL(i) + hasU(i);
    // interior start near the warm start
    for (Eigen::Index i = 0; i < n; ++i) {
      double l = lo(i), h = hi(i);
      const double width = (hasL(i) && hasU(i)) ? h - l : 1.0;
      const double margin = 0.05 * width;
      if (hasL(i)) x(i) = std::max(x(i), l + margin);
      if (hasU(i)) x(i) = std::min(x(i), h - margin);
    }
    Eigen::VectorXd g = A * x + c;
    const Eigen::VectorXd sc0 = scales(c, x);
    zl = Eigen::VectorXd::Zero(n);
    zu = Eigen::VectorXd::Zero(n);
    for (Eigen::Index i = 0; i < n; ++i) {
      if (hasL(i)) zl(i) = std::max(g(i), 0.0) + 1e-2 * sc0(i);
      if (hasU(i)) zu(i) = std::max(-g(i), 0.0) + 1e-2 * sc0(i);
    }
    if (m == 0) m = 1;
    Eigen::VectorXd sl(n), su(n), d(n), rhs(n), dx(n), dzl(n), dzu(n);
    Eigen::VectorXd bx = x, bzl = zl, bzu = zu;  // the iterate with the smallest KKT residual
    double bestKkt = std::numeric_limits<double>::infinity();
    for (;;) {
      g.noalias() = A * x;
      g += c;
      double mu = 0.0;
      const Eigen::VectorXd sc = scales(c, x);
      const Eigen::VectorXd rd = g - zl + zu;
      double cmax = 0.0, stat = 0.0;  // worst row, relative to its scale
      for (Eigen::Index i = 0; i < n; ++i) {
        sl(i) = hasL(i) ? x(i) - lo(i) : 1.0;
        su(i) = hasU(i) ? hi(i) - x(i) : 1.0;
        const double ci = (hasL(i) ? sl(i) * zl(i) : 0.0) + (hasU(i) ? su(i) * zu(i) : 0.0);
        mu += ci;
        cmax = std::max(cmax, ci / sc(i));
        stat = std::max(stat, std::abs(rd(i)) / sc(i));
      }
      mu /= m;
      // done when the iterate itself satisfies the KKT test (with margin), or when the
      // barrier is spent (then the active-set polish finishes)
      const double kkt = residualWithGradient(g, sc, lo, hi, x);
      if (kkt < bestKkt) {
        bestKkt = kkt;
        bx = x;
        bzl = zl;
        bzu = zu;
      }
      if (kkt <= settle * tol) return;
      if (cmax < 1e-6 * settle * tol && stat < 1e-6 * settle * tol) return;
      if (steps >= maxSteps) {
        why = "interior point ran out of steps";
        return;  // the caller polishes and checks the residual anyway
      }
      ++steps;
      for (Eigen::Index i = 0; i < n; ++i)
        d(i) = (hasL(i) ? zl(i) / sl(i) : 0.0) + (hasU(i) ? zu(i) / su(i) : 0.0);
      if (!d.allFinite() || !factorDiagonal(d)) {
        // the barrier is exhausted in floating point (a slack rounded to zero): the best
        // iterate so far goes to the polish
        x = bx;
        zl = bzl;
        zu = bzu;
        return;
      }
      auto direction = [&](const Eigen::VectorXd& cl, const Eigen::VectorXd& cu) {
        // complementarity targets: sl*zl -> cl, su*zu -> cu
        for (Eigen::Index i = 0; i < n; ++i) {
          rhs(i) = -rd(i);
          if (hasL(i)) rhs(i) += (cl(i) - sl(i) * zl(i)) / sl(i);
          if (hasU(i)) rhs(i) -= (cu(i) - su(i) * zu(i)) / su(i);
        }
        dx = chol.solve(rhs);
        for (Eigen::Index i = 0; i < n; ++i) {
          dzl(i) = hasL(i) ? (cl(i) - sl(i) * zl(i) - zl(i) * dx(i)) / sl(i) : 0.0;
          dzu(i) = hasU(i) ? (cu(i) - su(i) * zu(i) + zu(i) * dx(i)) / su(i) : 0.0;
        }
      };
      auto maxStep = [&]() {
        double a = 1.0;
        for (Eigen::Index i = 0; i < n; ++i) {
          if (hasL(i)) {
            if (dx(i) < 0) a = std::min(a, -sl(i) / dx(i));
            if (dzl(i) < 0) a = std::min(a, -zl(i) / dzl(i));
          }
          if (hasU(i)) {
            if (dx(i) > 0) a = std::min(a, su(i) / dx(i));
            if (dzu(i) < 0) a = std::min(a, -zu(i) / dzu(i));
          }
        }
        return a;
      };
      const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
      direction(zero, zero);  // affine predictor
      const double aaff = maxStep();
      double muaff = 0.0;
      for (Eigen::Index i = 0; i < n; ++i) {
        if (hasL(i)) muaff += (sl(i) + aaff * dx(i)) * (zl(i) + aaff * dzl(i));
        if (hasU(i)) muaff += (su(i) - aaff * dx(i)) * (zu(i) + aaff * dzu(i));
      }
      muaff /= m;
      const double sigma = std::pow(std::max(muaff, 0.0) / mu, 3.0);
      Eigen::VectorXd cl(n), cu(n);
      for (Eigen::Index i = 0; i < n; ++i) {
        cl(i) = sigma * mu - dx(i) * dzl(i);
        cu(i) = sigma * mu + dx(i) * dzu(i);
      }
      direction(cl, cu);  // corrector
      const double a = std::min(1.0, 0.995 * maxStep());
      x += a * dx;
      zl += a * dzl;
      zu += a * dzu;
      if (!x.allFinite() || !zl.allFinite() || !zu.allFinite()) {
        x = bx;
        zl = bzl;
        zu = bzu;
        return;
      }
    }
  }
};

BoxQPSolver::BoxQPSolver(const SpMat& A) : own_(new BoxQPShared(A)), impl_(new Impl(*own_)) {}
BoxQPSolver::BoxQPSolver(BoxQPShared& shared) : impl_(new Impl(shared)) {}
BoxQPSolver::~BoxQPSolver() = default;

BoxQPResult BoxQPSolver::solve(const Eigen::VectorXd& c, const Eigen::VectorXd& lo,
                               const Eigen::VectorXd& hi, Eigen::VectorXd& x,
                               const BoxQPOptions& opt) {
  Impl& s = *impl_;
  BoxQPResult res;
  const Eigen::Index n = s.A.rows();
  if (c.size() != n || lo.size() != n || hi.size() != n) {
    res.message = "dimension mismatch";
    return res;
  }
  if (x.size() != n) x = Eigen::VectorXd::Zero(n);
  for (Eigen::Index i = 0; i < n; ++i)
    if (lo(i) > hi(i)) {
      res.message = "empty box (lo > hi)";
      return res;
    }
  auto finish = [&](const std::string& how) {
    res.iterations = res.pdasIterations + res.ipmIterations;
    res.residual = kktResidual(s.A, c, lo, hi, x);
    res.ok = res.residual <= opt.tolerance && x.allFinite();
    std::ostringstream m;
    m << how << "; " << res.pdasIterations << " active-set step(s), " << res.ipmIterations
      << " interior-point step(s), KKT residual " << res.residual;
    if (!res.ok) m << " > tolerance " << opt.tolerance;
    res.message = m.str();
    return res;
  };
  // warm start already optimal?
  if (kktResidual(s.A, c, lo, hi, x) <= 1e-3 * opt.tolerance) return finish("warm start optimal");

  // the first active set: what the first step from an empty one would add (the warm start's
  // worst violators, as the damping and the cap allow), saving that step's solve
  std::vector<signed char> state(n, 0);
  {
    std::vector<double> scratch;
    const double cut =
        additionThreshold(x, state, lo, hi, opt.addFraction, opt.addCap, 0.0, scratch);
    for (Eigen::Index i = 0; i < n; ++i) state[i] = violatedBound(x(i), lo(i), hi(i), cut);
  }
  std::string why;
  const int pdasBudget = std::max(1, opt.maxIterations / 2);
  int rc = 0;
  if (opt.interiorPointFirst)
    why = "interior point requested";
  else
    rc = s.pdas(c, lo, hi, state, x, pdasBudget, res.pdasIterations, opt.tolerance, opt.addFraction,
                opt.addCap, why);
  if (rc == 1) {
    const double r = kktResidual(s.A, c, lo, hi, x);
    if (r <= opt.tolerance) return finish("primal-dual active set converged");
    why = "active set settled with KKT residual above tolerance";
  }
  if (rc < 0) return finish(why);
  // fallback: interior point, then polish with PDAS from its active sets
  const std::string pdasWhy = why;
  Eigen::VectorXd zl, zu;
  // what PDAS left of the budget (at least half of it), but at most 200 steps: each is a
  // factorization, and the interior point takes 20 to 40 on the BBW models
  const int ipmBudget = std::max(1, std::min(200, opt.maxIterations - res.pdasIterations));
  s.ipm(c, lo, hi, x, zl, zu, ipmBudget, res.ipmIterations, opt.tolerance, why);
  if (kktResidual(s.A, c, lo, hi, x) <= opt.tolerance)
    return finish(pdasWhy + "; interior point converged");
  const Eigen::VectorXd xip = x;
  const Eigen::VectorXd sc = s.scales(c, x);
  for (Eigen::Index i = 0; i < n; ++i) {
    state[i] = 0;
    // at a bound when the multiplier dominates the distance
    if (std::isfinite(lo(i)) && (x(i) - lo(i)) * sc(i) < zl(i)) state[i] = -1;
    if (std::isfinite(hi(i)) && (hi(i) - x(i)) * sc(i) < zu(i)) state[i] = 1;
  }
  int polish = 0;
  rc = s.pdas(c, lo, hi, state, x, 50, polish, opt.tolerance, 0.0, 0, why);  // plain PDAS
  res.pdasIterations += polish;
  if (rc == 1 && kktResidual(s.A, c, lo, hi, x) <= opt.tolerance)
    return finish(pdasWhy + "; interior point + active-set polish converged");
  // polish failed: keep the interior point (clipped onto the box) if it is good enough
  x = xip.cwiseMax(lo).cwiseMin(hi);
  return finish(pdasWhy + "; interior point (polish: " + why + ")");
}

}  // namespace deform
