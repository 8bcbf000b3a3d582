// The box QP solver (deform/src/qp_solver.h) against an exhaustive oracle and across its
// strategies. A is sparse symmetric positive definite but not an M-matrix (positive
// off-diagonal entries, like the bilaplacian), the case in which a plain primal-dual active set
// can cycle.
//
// Oracle for small n: every assignment of each variable to {lo, free, hi} (3^n of them) gives
// an equality-constrained problem, solved densely; the one whose solution is feasible and whose
// multipliers have the right signs is the unique minimizer (A is positive definite).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <random>
#include <vector>

#include "qp_solver.h"

namespace {

using SpMat = Eigen::SparseMatrix<double>;

// A = B'B + 0.05 I with B sparse random (band plus a few far entries): positive definite,
// entries of both signs off the diagonal.
SpMat randomSpd(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> N(0.0, 1.0);
  std::uniform_int_distribution<int> pick(0, n - 1);
  std::vector<Eigen::Triplet<double>> t;
  for (int i = 0; i < n; ++i) {
    t.emplace_back(i, i, 1.0 + std::abs(N(rng)));
    if (i + 1 < n) t.emplace_back(i, i + 1, 0.6 * N(rng));
    if (i + 3 < n) t.emplace_back(i, i + 3, 0.4 * N(rng));
    t.emplace_back(i, pick(rng), 0.2 * N(rng));
  }
  SpMat B(n, n);
  B.setFromTriplets(t.begin(), t.end());
  SpMat I(n, n);
  I.setIdentity();
  SpMat A = SpMat(B.transpose() * B) + 0.05 * I;
  A.makeCompressed();
  return A;
}

Eigen::VectorXd randomVector(int n, unsigned seed, double scale) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> N(0.0, scale);
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) v(i) = N(rng);
  return v;
}

// Exhaustive minimizer of 1/2 x'Ax + c'x on [lo, hi] (n <= 9).
Eigen::VectorXd oracle(const SpMat& As, const Eigen::VectorXd& c, const Eigen::VectorXd& lo,
                       const Eigen::VectorXd& hi) {
  const Eigen::MatrixXd A(As);
  const int n = static_cast<int>(c.size());
  int total = 1;
  for (int i = 0; i < n; ++i) total *= 3;
  for (int code = 0; code < total; ++code) {
    std::vector<int> state(n);  // 0 lo, 1 free, 2 hi
    for (int i = 0, k = code; i < n; ++i, k /= 3) state[i] = k % 3;
    Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
    std::vector<int> freeIdx;
    for (int i = 0; i < n; ++i) {
      if (state[i] == 0) x(i) = lo(i);
      if (state[i] == 2) x(i) = hi(i);
      if (state[i] == 1) freeIdx.push_back(i);
    }
    const int m = static_cast<int>(freeIdx.size());
    if (m > 0) {
      Eigen::MatrixXd Aff(m, m);
      Eigen::VectorXd r(m);
      for (int a = 0; a < m; ++a) {
        r(a) = -c(freeIdx[a]);
        for (int j = 0; j < n; ++j)
          if (state[j] != 1) r(a) -= A(freeIdx[a], j) * x(j);
        for (int b = 0; b < m; ++b) Aff(a, b) = A(freeIdx[a], freeIdx[b]);
      }
      const Eigen::VectorXd xf = Aff.llt().solve(r);
      for (int a = 0; a < m; ++a) x(freeIdx[a]) = xf(a);
    }
    const Eigen::VectorXd g = A * x + c;
    bool ok = true;
    for (int i = 0; i < n && ok; ++i) {
      if (state[i] == 1) ok = x(i) >= lo(i) - 1e-12 && x(i) <= hi(i) + 1e-12;
      if (state[i] == 0) ok = g(i) >= -1e-12;
      if (state[i] == 2) ok = g(i) <= 1e-12;
    }
    if (ok) return x;
  }
  ADD_FAILURE() << "no KKT point found";
  return Eigen::VectorXd::Zero(n);
}

deform::BoxQPResult solveWith(const SpMat& A, const Eigen::VectorXd& c, const Eigen::VectorXd& lo,
                              const Eigen::VectorXd& hi, double addFraction, int addCap,
                              bool interiorPoint, Eigen::VectorXd& x) {
  deform::BoxQPSolver solver(A);
  deform::BoxQPOptions opt;
  opt.addFraction = addFraction;
  opt.addCap = addCap;
  opt.interiorPointFirst = interiorPoint;
  x = Eigen::VectorXd::Zero(c.size());  // a cold start: every variable's bound is decided
  return solver.solve(c, lo, hi, x, opt);
}

struct Strategy {
  double addFraction;
  int addCap;
  bool interiorPoint;
};
const Strategy kStrategies[] = {
    {0.7, 4, false},                     // the default
    {0.0, 0, false},                     // plain primal-dual active set
    {0.0, 1, false},                     // one addition at a time, then doubling
    {0.9, 1000, false}, {0.7, 4, true},  // interior point, then the active-set polish
};

}  // namespace

TEST(BoxQP, SmallProblemsMatchExhaustiveOracle) {
  int activeSeen = 0;
  for (unsigned seed = 1; seed <= 40; ++seed) {
    const int n = 7;
    const SpMat A = randomSpd(n, seed);
    const Eigen::VectorXd c = randomVector(n, 1000 + seed, 3.0);
    // BBW's box [0, 1] for most problems; mixed one-sided and two-sided boxes for the rest
    Eigen::VectorXd lo = Eigen::VectorXd::Zero(n), hi = Eigen::VectorXd::Ones(n);
    if (seed % 4 == 0) {
      lo(1) = -std::numeric_limits<double>::infinity();
      hi(2) = std::numeric_limits<double>::infinity();
      lo(3) = -2.5;
      hi(3) = -0.5;
    }
    const Eigen::VectorXd want = oracle(A, c, lo, hi);
    for (int i = 0; i < n; ++i) activeSeen += want(i) == lo(i) || want(i) == hi(i);
    for (const Strategy& s : kStrategies) {
      Eigen::VectorXd x;
      const deform::BoxQPResult r =
          solveWith(A, c, lo, hi, s.addFraction, s.addCap, s.interiorPoint, x);
      ASSERT_TRUE(r.ok) << "seed " << seed << ": " << r.message;
      EXPECT_LT((x - want).cwiseAbs().maxCoeff(), 1e-8)
          << "seed " << seed << " fraction " << s.addFraction << " cap " << s.addCap
          << " interior point " << s.interiorPoint << ": " << r.message;
      EXPECT_LE(r.residual, 1e-8);
    }
  }
  EXPECT_GT(activeSeen, 40);  // the problems do exercise the bounds
}

TEST(BoxQP, StrategiesAgreeOnALargerProblem) {
  // n = 400 with a fifth or more of the variables at a bound: the capped additions need many steps,
  // the plain method few; all must reach the same minimizer.
  const int n = 400;
  const SpMat A = randomSpd(n, 7);
  const Eigen::VectorXd c = randomVector(n, 8, 4.0) + Eigen::VectorXd::Constant(n, 1.0);
  const Eigen::VectorXd lo = Eigen::VectorXd::Zero(n), hi = Eigen::VectorXd::Ones(n);
  Eigen::VectorXd ref;
  const deform::BoxQPResult r0 = solveWith(A, c, lo, hi, 0.7, 4, true, ref);
  ASSERT_TRUE(r0.ok) << r0.message;
  int atBound = 0;  // (the interior point's are within its tolerance of the bound)
  for (int i = 0; i < n; ++i) atBound += ref(i) < 1e-9 || ref(i) > 1.0 - 1e-9;
  EXPECT_GT(atBound, n / 5);
  for (const Strategy& s : kStrategies) {
    Eigen::VectorXd x;
    const deform::BoxQPResult r =
        solveWith(A, c, lo, hi, s.addFraction, s.addCap, s.interiorPoint, x);
    ASSERT_TRUE(r.ok) << r.message;
    EXPECT_LT((x - ref).cwiseAbs().maxCoeff(), 1e-7)
        << "fraction " << s.addFraction << " cap " << s.addCap << ": " << r.message;
    // every strategy ends on the box exactly
    EXPECT_GE(x.minCoeff(), 0.0);
    EXPECT_LE(x.maxCoeff(), 1.0);
  }
}

TEST(BoxQP, CapLimitsTheFirstActiveSet) {
  // With a cap of 1 the first step holds one variable at a bound, so reaching an active set of
  // k variables takes more than log2(k) steps; without a cap the first step adds every violator.
  const int n = 400;
  const SpMat A = randomSpd(n, 11);
  const Eigen::VectorXd c = randomVector(n, 12, 4.0);
  const Eigen::VectorXd lo = Eigen::VectorXd::Zero(n), hi = Eigen::VectorXd::Ones(n);
  Eigen::VectorXd x1, x0;
  const deform::BoxQPResult capped = solveWith(A, c, lo, hi, 0.0, 1, false, x1);
  const deform::BoxQPResult plain = solveWith(A, c, lo, hi, 0.0, 0, false, x0);
  ASSERT_TRUE(capped.ok && plain.ok) << capped.message << " / " << plain.message;
  int atBound = 0;
  for (int i = 0; i < n; ++i) atBound += x1(i) == 0.0 || x1(i) == 1.0;
  ASSERT_GT(atBound, 64);
  EXPECT_GE(capped.pdasIterations, 7);  // 1, 2, 4, ..., 64 < atBound
  EXPECT_GT(capped.pdasIterations, plain.pdasIterations);
}

TEST(BoxQP, OneSolverReusedAcrossProblems) {
  // BBW solves every handle on one solver per thread: each solve restarts from the shared
  // factor (copied into the previous solve's storage), so results must not depend on order.
  const int n = 300;
  const SpMat A = randomSpd(n, 21);
  const Eigen::VectorXd lo = Eigen::VectorXd::Zero(n), hi = Eigen::VectorXd::Ones(n);
  deform::BoxQPShared shared(A);
  ASSERT_TRUE(shared.ok());
  deform::BoxQPSolver reused(shared);
  for (unsigned k = 0; k < 4; ++k) {
    const Eigen::VectorXd c = randomVector(n, 30 + k, 4.0);
    Eigen::VectorXd fresh, again = Eigen::VectorXd::Zero(n);
    const deform::BoxQPResult rf = solveWith(A, c, lo, hi, 0.7, 4, false, fresh);
    const deform::BoxQPResult ra = reused.solve(c, lo, hi, again, deform::BoxQPOptions());
    ASSERT_TRUE(rf.ok && ra.ok) << rf.message << " / " << ra.message;
    EXPECT_LT((again - fresh).cwiseAbs().maxCoeff(), 1e-9) << "problem " << k;
  }
}
