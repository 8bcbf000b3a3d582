// Box-constrained convex QP solver used by the bounded biharmonic weights (private header).
// The algorithm is described at the top of qp_solver.cpp.
#pragma once

#include <Eigen/Core>
#include <Eigen/Sparse>
#include <memory>
#include <string>

namespace deform {

/// min 1/2 x' A x + c' x  subject to  lo <= x <= hi, with A symmetric positive definite.
struct BoxQPOptions {
  double tolerance = 1e-8;   ///< relative KKT tolerance (see kktResidual)
  int maxIterations = 1000;  ///< steps per problem before giving up (reported, not silent)
  /// Damping of the active-set additions: a step adds only the variables that violate their
  /// bound by at least this fraction of the largest violation (0: all violators, plain PDAS).
  /// Releasing is limited by how far multiplier information travels (a ring of vertices per
  /// step), adding is not, so adding cautiously avoids building a far too large active set that
  /// must then be released ring by ring. Measured on spot: 0 -> 0.7 halves the work.
  double addFraction = 0.7;
  /// At most this many additions in the first step; the limit doubles after a step that
  /// releases no more than a quarter of the previous step's additions and halves (not below
  /// addCap) after one that releases more (0: no limit). A row addition or deletion of the
  /// factor costs about a fifth of a solve, and additions that are released again are pure
  /// waste, so many small steps beat a few big ones: on spot, tyra and bunny this cut the
  /// factor updates 3 to 5 times (bench/bbw/RESULTS.md).
  int addCap = 4;
  /// Skip the active-set phase: interior point from the start, then the active-set polish.
  /// A second, independent path to the same minimizer (tests and benchmarks compare them).
  bool interiorPointFirst = false;
  bool verbose = false;
};

struct BoxQPResult {
  bool ok = false;
  int iterations = 0;      ///< numeric factorizations used (PDAS steps + interior point steps)
  int pdasIterations = 0;  ///< primal-dual active set steps
  int ipmIterations = 0;   ///< interior point steps (0 unless PDAS needed the fallback)
  double residual = 0.0;   ///< relative KKT residual of the returned x
  std::string message;
};

/// Relative KKT residual of x for the box QP: the largest of
///   stationarity      |g_i| on free variables (lo < x < hi), g = A x + c,
///   dual feasibility  max(0, -g_i) at a lower bound, max(0, g_i) at an upper bound,
///   primal feasibility max(0, lo_i - x_i, x_i - hi_i) (relative to max(1, |bounds|)),
///   complementarity   |min(x_i - lo_i, hi_i - x_i) * g_i| on variables not at a bound,
/// with the gradient terms of row i divided by s_i = sum_j |A_ij| * max(||x||_inf, 1) + |c_i|
/// (the natural residual |x_i - clip(x_i - g_i / s_i)|, see qp_solver.cpp).
double kktResidual(const Eigen::SparseMatrix<double>& A, const Eigen::VectorXd& c,
                   const Eigen::VectorXd& lo, const Eigen::VectorXd& hi, const Eigen::VectorXd& x);

/// What the solvers of one matrix share (read-only once built, so threads may use it together):
/// A's fill-reducing ordering (AMD) and the LDL' factorization of A itself, from which every
/// solve starts (a copy, then one row deletion per initially active variable).
class BoxQPShared {
 public:
  /// A must stay alive while this is used.
  explicit BoxQPShared(const Eigen::SparseMatrix<double>& A);
  ~BoxQPShared();
  BoxQPShared(const BoxQPShared&) = delete;
  BoxQPShared& operator=(const BoxQPShared&) = delete;
  /// False when A is not positive definite.
  bool ok() const;
  /// X = A^-1 B (for B = -C: the unconstrained minimizers). Not thread-safe.
  Eigen::MatrixXd solve(const Eigen::MatrixXd& B);
  struct Impl;

 private:
  friend class BoxQPSolver;
  std::unique_ptr<Impl> impl_;
};

/// A reusable solver for one matrix A and many (c, lo, hi). Not thread-safe: use one per thread
/// (each owns its factorization workspaces and keeps its symbolic analysis across solves).
class BoxQPSolver {
 public:
  /// A must stay alive while the solver is used. Only its lower triangle is read.
  explicit BoxQPSolver(const Eigen::SparseMatrix<double>& A);
  /// A solver using shared's ordering and base factorization (shared must outlive it).
  explicit BoxQPSolver(BoxQPShared& shared);
  ~BoxQPSolver();
  BoxQPSolver(const BoxQPSolver&) = delete;
  BoxQPSolver& operator=(const BoxQPSolver&) = delete;

  /// x on input: a warm start (e.g. the unconstrained minimizer; clipped into the box).
  BoxQPResult solve(const Eigen::VectorXd& c, const Eigen::VectorXd& lo, const Eigen::VectorXd& hi,
                    Eigen::VectorXd& x, const BoxQPOptions& opt);

 private:
  struct Impl;
  std::unique_ptr<BoxQPShared> own_;  // declared first: outlives impl_
  std::unique_ptr<Impl> impl_;
};

/// Sparse Cholesky of an SPD matrix, CHOLMOD (supernodal) when available; analysis kept so that
/// factorize() of a matrix with the same pattern costs only the numeric phase.
class SparseCholesky {
 public:
  SparseCholesky();
  ~SparseCholesky();
  SparseCholesky(const SparseCholesky&) = delete;
  SparseCholesky& operator=(const SparseCholesky&) = delete;
  /// Symbolic analysis of A's pattern (lower triangle).
  bool analyze(const Eigen::SparseMatrix<double>& A);
  /// Numeric factorization; A has the analyzed pattern. False when A is not positive definite.
  bool factorize(const Eigen::SparseMatrix<double>& A);
  Eigen::VectorXd solve(const Eigen::VectorXd& b) const;
  Eigen::MatrixXd solve(const Eigen::MatrixXd& B) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace deform
