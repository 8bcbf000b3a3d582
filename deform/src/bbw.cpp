// Bounded biharmonic weights (Jacobson, Baran, Popovic, Sorkine 2011).
//
// Notation
//   V, T     #V by 3 vertices, #T by 4 tets (or #F by 3 triangles)
//   L, M, Q  cotangent Laplacian, lumped mass, Q = L M^-1 L (#V by #V)
//   b, bc    constrained vertices and their values: bc(i, j) = w_j(V(b(i)))
//   f        the free vertices (all but b), the same set for every handle
//   A = Q_ff, c_j = Q_fb bc(:, j): per handle j,  min 1/2 x'Ax + c_j'x,  0 <= x <= 1
//
// Why this is fast: the free set is common to all handles, so the unconstrained solutions
// x0_j = -A^-1 c_j (the warm starts, and the whole answer with --no-bounds) cost one
// factorization for every handle together; the box QPs then run on worker threads, each with one
// symbolic analysis that it reuses for all its handles and steps (see qp_solver.cpp).
#include <algorithm>
#include <atomic>
#include <chrono>
#include <limits>
#include <memory>
#include <mutex>
#include <sstream>
#include <thread>

#include "deform/deform.h"
#include "qp_solver.h"

namespace deform {

void normalizeRows(Eigen::MatrixXd& W) {
  for (Eigen::Index i = 0; i < W.rows(); ++i) {
    const double s = W.row(i).sum();
    if (std::abs(s) > 1e-300) W.row(i) /= s;
  }
}

bool bbwWeights(const Eigen::MatrixXd& V, const Eigen::MatrixXi& T, const HandleConstraints& hc,
                const BBWOptions& opt, Eigen::MatrixXd& W, SolveReport& report) {
  const auto t0 = std::chrono::steady_clock::now();
  report = SolveReport();
  const Eigen::Index n = V.rows();
  const Eigen::Index h = hc.bc.cols();
  if (h == 0) {
    report.message = "no handles";
    return false;
  }
  if (T.cols() != 4 && T.cols() != 3) {
    report.message = "elements must be tetrahedra (4 columns) or triangles (3 columns)";
    return false;
  }
  if (hc.b.size() == 0) {
    report.message = "no mesh vertex is constrained by any handle";
    return false;
  }
  const Eigen::SparseMatrix<double> L = cotangentLaplacian(V, T);
  const Eigen::SparseMatrix<double> M = massMatrix(V, T);
  const Eigen::SparseMatrix<double> Q = bilaplacian(L, M);

  // free / fixed split
  std::vector<int> slot(n, -1);  // index among free vertices, or -1 when fixed
  std::vector<char> fixed(n, 0);
  for (Eigen::Index k = 0; k < hc.b.size(); ++k) fixed[hc.b(k)] = 1;
  std::vector<int> freeIdx;
  for (Eigen::Index i = 0; i < n; ++i)
    if (!fixed[i]) {
      slot[i] = static_cast<int>(freeIdx.size());
      freeIdx.push_back(static_cast<int>(i));
    }
  const Eigen::Index nf = static_cast<Eigen::Index>(freeIdx.size());
  std::vector<int> bslot(n, -1);
  for (Eigen::Index k = 0; k < hc.b.size(); ++k) bslot[hc.b(k)] = static_cast<int>(k);

  std::vector<Eigen::Triplet<double>> tff, tfb;
  for (int k = 0; k < Q.outerSize(); ++k)
    for (Eigen::SparseMatrix<double>::InnerIterator it(Q, k); it; ++it) {
      const int r = static_cast<int>(it.row()), col = static_cast<int>(it.col());
      if (slot[r] < 0) continue;
      if (slot[col] >= 0)
        tff.emplace_back(slot[r], slot[col], it.value());
      else
        tfb.emplace_back(slot[r], bslot[col], it.value());
    }
  Eigen::SparseMatrix<double> A(nf, nf), B(nf, hc.b.size());
  A.setFromTriplets(tff.begin(), tff.end());
  B.setFromTriplets(tfb.begin(), tfb.end());
  A.makeCompressed();
  const Eigen::MatrixXd C = B * hc.bc;  // nf by h

  W.resize(n, h);
  for (Eigen::Index k = 0; k < hc.b.size(); ++k) W.row(hc.b(k)) = hc.bc.row(k);

  Eigen::MatrixXd X0;
  std::unique_ptr<BoxQPShared> shared;
  if (nf > 0) {
    shared.reset(new BoxQPShared(A));
    if (!shared->ok()) {
      report.message =
          "the bilaplacian restricted to the free vertices is not positive definite (a part of "
          "the mesh without any handle, or degenerate tetrahedra?)";
      return false;
    }
    X0 = shared->solve(Eigen::MatrixXd(-C));
    if (!X0.allFinite()) {
      report.message = "unconstrained biharmonic solve produced non-finite values";
      return false;
    }
  }
  report.handle_iterations.assign(h, 0);
  report.handle_residuals.assign(h, 0.0);
  bool allOk = true;
  std::string firstFailure;

  if (!opt.bounds || nf == 0) {
    const Eigen::VectorXd inf =
        Eigen::VectorXd::Constant(nf, std::numeric_limits<double>::infinity());
    for (Eigen::Index j = 0; j < h; ++j) {
      const Eigen::VectorXd x = nf ? Eigen::VectorXd(X0.col(j)) : Eigen::VectorXd();
      report.handle_residuals[j] = nf ? kktResidual(A, C.col(j), -inf, inf, x) : 0.0;
      for (Eigen::Index k = 0; k < nf; ++k) W(freeIdx[k], j) = x(k);
      if (report.handle_residuals[j] > opt.tolerance) {
        allOk = false;
        if (firstFailure.empty())
          firstFailure = "handle " + std::to_string(j) + ": linear solve inaccurate";
      }
    }
  } else {
    const Eigen::VectorXd lo = Eigen::VectorXd::Zero(nf), hi = Eigen::VectorXd::Ones(nf);
    BoxQPOptions qo;
    qo.tolerance = opt.tolerance;
    qo.maxIterations = opt.max_iterations;
    qo.addFraction = opt.add_fraction;
    qo.addCap = opt.add_cap;
    qo.interiorPointFirst = opt.interior_point;
    int threads =
        opt.threads > 0 ? opt.threads : static_cast<int>(std::thread::hardware_concurrency());
    threads = std::max(1, std::min<int>(threads, static_cast<int>(h)));
    // Longest first (the count of bound violations of the warm start predicts the work), so that
    // one expensive handle does not start last and leave the other threads idle.
    std::vector<int> order(h);
    std::vector<Eigen::Index> violations(h, 0);
    for (Eigen::Index j = 0; j < h; ++j) {
      order[j] = static_cast<int>(j);
      for (Eigen::Index k = 0; k < nf; ++k) violations[j] += X0(k, j) < 0.0 || X0(k, j) > 1.0;
    }
    std::stable_sort(order.begin(), order.end(),
                     [&](int a, int b) { return violations[a] > violations[b]; });
    std::atomic<int> next(0);
    std::mutex mu;
    std::vector<BoxQPResult> results(h);
    auto worker = [&]() {
      std::unique_ptr<BoxQPSolver> solver;
      for (;;) {
        const int slot = next.fetch_add(1);
        if (slot >= h) break;
        const int j = order[slot];
        if (!solver) solver.reset(new BoxQPSolver(*shared));
        Eigen::VectorXd x = X0.col(j);
        const Eigen::VectorXd c = C.col(j);
        results[j] = solver->solve(c, lo, hi, x, qo);
        std::lock_guard<std::mutex> lock(mu);
        for (Eigen::Index k = 0; k < nf; ++k) W(freeIdx[k], j) = x(k);
      }
    };
    std::vector<std::thread> pool;
    for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
    worker();
    for (auto& th : pool) th.join();
    for (Eigen::Index j = 0; j < h; ++j) {
      report.handle_iterations[j] = results[j].iterations;
      report.handle_residuals[j] = results[j].residual;
      if (!results[j].ok) {
        allOk = false;
        if (firstFailure.empty())
          firstFailure = "handle " + std::to_string(j) + ": " + results[j].message;
      }
    }
    if (allOk && h > 0) {
      // summarize which algorithm did it
      int ipm = 0;
      for (const auto& r : results) ipm += r.ipmIterations > 0;
      std::ostringstream m;
      m << "converged (primal-dual active set";
      if (ipm) m << ", interior-point fallback for " << ipm << " handle(s)";
      m << ")";
      report.message = m.str();
    }
  }
  for (Eigen::Index j = 0; j < h; ++j) {
    report.iterations += report.handle_iterations[j];
    report.max_iterations = std::max(report.max_iterations, report.handle_iterations[j]);
    report.kkt_residual = std::max(report.kkt_residual, report.handle_residuals[j]);
  }
  if (opt.normalize) normalizeRows(W);
  report.ok = allOk;
  if (!allOk)
    report.message = "BBW solve did not converge: " + firstFailure;
  else if (report.message.empty())
    report.message = "converged (linear solve, no bounds)";
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return allOk;
}

}  // namespace deform
