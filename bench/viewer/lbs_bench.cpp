// Times the viewer's per-frame deformation: LBS of 100,000 vertices with 6 handles on the CPU
// (one dense product, deform::applyPose), to decide between CPU and GPU skinning.
#include <chrono>
#include <cstdio>
#include "deform/deform.h"
int main() {
  const int n = 100000, h = 6;
  Eigen::MatrixXd V = Eigen::MatrixXd::Random(n, 3), W = Eigen::MatrixXd::Random(n, h).cwiseAbs();
  deform::normalizeRows(W);
  Eigen::MatrixXd A = deform::lbsMatrix(V, W);
  deform::Pose P = deform::identityPose(h);
  P(3, 1) += 0.5;
  double best = 1e9;
  Eigen::MatrixXd Vp;
  for (int r = 0; r < 50; ++r) {
    auto t0 = std::chrono::steady_clock::now();
    Vp = deform::applyPose(A, P);
    double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (s < best) best = s;
  }
  std::printf("applyPose %d vertices x %d handles: best %.2f ms (check %g)\n", n, h, best * 1e3,
              Vp.sum());
}
