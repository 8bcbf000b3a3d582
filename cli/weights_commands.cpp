// `scadform weights` and `scadform deform`: skinning weights (nearest, linear, bounded
// biharmonic) for a set of handles, and linear blend skinning of a pose. Argument parsing only;
// the work is in deform/ (deform/README.md documents the file formats).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <iostream>
#include <string>

#include "commands.h"
#include "deform/deform.h"
#include "deform_input.h"

namespace scadform {
namespace {

const char* kWeightsUsage =
    "usage: scadform weights IN --handles H.txt -o W.txt [--format lbs|dmat|plain]\n"
    "                        [--method nearest|linear|bbw] [--no-bounds] [--no-normalize]\n"
    "                        [--handle-tolerance T] [--tolerance K] [--threads N]\n"
    "                        [--qp-damping F] [--qp-cap N] [--qp-interior-point]\n"
    "                        [--switches S] [--refine] [--max-faces N] [--voxel-split 5|6]\n"
    "                        [--voxel D]\n"
    "       scadform weights --vertices V.txt --tets T.txt --handles H.txt -o W.txt ...\n"
    "  IN: .scad (rendered), .stl/.off/.obj (TetGen, handles inserted), .mesh, .node/.ele,\n"
    "      .vtk, voxel_info.txt\n"
    "  --handle-tolerance T: the homework's rule: a handle constrains the vertices within T\n"
    "      of it and nothing else (a handle that constrains none is a warning)\n"
    "  --format: lbs (default; the homework's LBS matrix), dmat (libigl text), plain (#V x #H)\n";
const char* kDeformUsage =
    "usage: scadform deform IN --handles H.txt --pose P.txt -o OUT.{stl,off,obj,mesh,vtk}\n"
    "                       [--method nearest|linear|bbw] [--weights W] [--no-bounds]\n"
    "                       [--no-normalize] [--handle-tolerance T] [--tolerance K]\n"
    "                       [--threads N] [--switches S] [--refine] [--max-faces N]\n"
    "                       [--voxel-split 5|6] [--voxel D]\n"
    "  --weights W: weights saved by `scadform weights` (lbs, dmat or plain) instead of\n"
    "      computing them\n";

struct Options {
  deform::InputSpec in;
  std::string handlesPath, out, posePath, weightsPath;
  std::string method = "bbw";
  std::string format;
  deform::BBWOptions bbw;
  double handleTolerance = -1;
};

// Parses the options both commands share; returns -1 to go on, else an exit code.
int parse(int argc, char** argv, bool deformCmd, Options& o) {
  const char* text = deformCmd ? kDeformUsage : kWeightsUsage;
  for (int i = 1; i < argc; ++i) {
    const int input = parseInputOption(argc, argv, i, text, o.in);
    if (input > 0) return input;
    if (input == 0) continue;
    const std::string a = argv[i];
    auto value = [&](std::string& v) { return optionValue(argc, argv, i, v); };
    std::string v;
    if (a == "-o" || a == "--output") {
      if (!value(o.out)) return usage(text, "-o needs a file name");
    } else if (a == "--handles") {
      if (!value(o.handlesPath)) return usage(text, "--handles needs a file name");
    } else if (a == "--method") {
      if (!value(o.method) || (o.method != "nearest" && o.method != "linear" && o.method != "bbw"))
        return usage(text, "--method must be nearest, linear or bbw");
    } else if (a == "--no-bounds") {
      o.bbw.bounds = false;
    } else if (a == "--no-normalize") {
      o.bbw.normalize = false;
    } else if (a == "--handle-tolerance") {
      if (!value(v) || !parseNumber(v, o.handleTolerance) || o.handleTolerance < 0)
        return usage(text, "--handle-tolerance needs a non-negative distance");
    } else if (a == "--tolerance") {
      if (!value(v) || !parseNumber(v, o.bbw.tolerance) || !(o.bbw.tolerance > 0))
        return usage(text, "--tolerance needs a positive KKT tolerance");
    } else if (a == "--qp-interior-point") {
      o.bbw.interior_point = true;
    } else if (a == "--qp-damping") {
      if (!value(v) || !parseNumber(v, o.bbw.add_fraction) || o.bbw.add_fraction < 0 ||
          o.bbw.add_fraction >= 1)
        return usage(text, "--qp-damping needs a fraction in [0, 1)");
    } else if (a == "--qp-cap") {
      long n;
      if (!value(v) || !parseInteger(v, n) || n < 0 || n > 1000000000)
        return usage(text, "--qp-cap needs a count of additions (0: no limit)");
      o.bbw.add_cap = static_cast<int>(n);
    } else if (a == "--threads") {
      long n;
      if (!value(v) || !parseInteger(v, n) || n < 0 || n > 1024)
        return usage(text, "--threads needs a thread count (0: all cores)");
      o.bbw.threads = static_cast<int>(n);
    } else if (!deformCmd && a == "--format") {
      if (!value(o.format) || (o.format != "lbs" && o.format != "dmat" && o.format != "plain"))
        return usage(text, "--format must be lbs, dmat or plain");
    } else if (deformCmd && a == "--pose") {
      if (!value(o.posePath)) return usage(text, "--pose needs a file name");
    } else if (deformCmd && a == "--weights") {
      if (!value(o.weightsPath)) return usage(text, "--weights needs a file name");
    } else if (a == "-h" || a == "--help") {
      std::cout << text;
      return 0;
    } else if (!a.empty() && a[0] == '-') {
      return usage(text, "unknown option '" + a + "'");
    } else if (o.in.path.empty()) {
      o.in.path = a;
    } else {
      return usage(text, "more than one input file ('" + o.in.path + "', '" + a + "')");
    }
  }
  if (o.out.empty()) return usage(text, "no output file (-o OUT)");
  if (o.handlesPath.empty()) return usage(text, "no handles file (--handles H.txt)");
  if (deformCmd && o.posePath.empty()) return usage(text, "no pose file (--pose P.txt)");
  if (o.in.path.empty() && o.in.verticesPath.empty() && o.in.tetsPath.empty())
    return usage(text, "no input file");
  return -1;
}

struct Computed {
  deform::LoadedInput loaded;
  deform::Handles H;
  deform::HandleConstraints hc;
  Eigen::MatrixXd W;
  deform::SolveReport report;
  double seconds = 0;
  double cpuSeconds = 0;  // all threads (tells the real cost on a loaded machine)
};

// Loads the mesh and handles and computes (or reads) the weights; -1 to go on, else exit code.
int computeWeights(Options& o, Computed& c) {
  std::string error;
  if (!deform::readHandles(o.handlesPath, c.H, error)) {
    std::cerr << "scadform: " << error << "\n";
    return 2;
  }
  if (c.H.CE.rows() > 0) {
    std::cerr << "scadform: " << o.handlesPath << ": cage edges are not supported ("
              << c.H.CE.rows() << " in the file); use point or bone handles\n";
    return 2;
  }
  if (c.H.count() == 0) {
    std::cerr << "scadform: " << o.handlesPath << ": no point or bone handles\n";
    return 2;
  }
  o.in.handles = geometryOf(c.H);
  if (!loadDeformInput(o.in, c.loaded, error)) {
    std::cerr << "scadform: " << error << "\n";
    return c.loaded.unreadable ? 2 : 1;
  }
  for (const std::string& n : c.loaded.notes) std::cerr << "scadform: " << n << "\n";
  const deform::TetMesh& M = c.loaded.mesh;
  deform::HandleRule rule;
  if (o.handleTolerance >= 0) {
    rule.tolerance = o.handleTolerance;
  } else if (!c.loaded.handlesInserted && M.T.rows() > 0) {
    // voxel and fixed meshes: a handle within half a mean edge of a vertex snaps to it
    double edge = 0;
    for (Eigen::Index t = 0; t < M.T.rows(); ++t)
      edge += (M.V.row(M.T(t, 0)) - M.V.row(M.T(t, 1))).norm();
    rule.snap_distance = 0.5 * edge / static_cast<double>(M.T.rows());
  }
  if (!deform::handleConstraints(M.V, c.H, rule, c.hc, error)) {
    std::cerr << "scadform: " << o.handlesPath << ": " << error << "\n";
    return 1;
  }
  for (const std::string& w : c.hc.warnings) std::cerr << "scadform: warning: " << w << "\n";
  const auto t0 = std::chrono::steady_clock::now();
  const std::clock_t cpu0 = std::clock();
  if (!o.weightsPath.empty()) {
    if (!deform::readWeights(o.weightsPath, M.V, c.H.count(), c.W, error)) {
      std::cerr << "scadform: " << error << "\n";
      return 2;
    }
    c.report.ok = true;
    o.method = "file";
  } else if (o.method == "nearest") {
    c.W = deform::nearestWeights(M.V, c.H, c.hc);
    c.report.ok = true;
  } else if (o.method == "linear") {
    c.W = deform::linearWeights(M.V, c.H, c.hc, o.bbw.normalize);
    c.report.ok = true;
  } else if (!deform::bbwWeights(M.V, M.T, c.hc, o.bbw, c.W, c.report)) {
    std::cerr << "scadform: " << c.report.message << "\n";
    return 1;
  }
  c.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  c.cpuSeconds = static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC;
  return -1;
}

void printSummary(const char* cmd, const Options& o, const Computed& c) {
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "%s: %lld vertices, %lld tets, %d handles, method %s, %.3f s (mesh %.3f s), "
                "%d iterations, KKT residual %.3g, cpu %.3f s\n",
                cmd, static_cast<long long>(c.loaded.mesh.V.rows()),
                static_cast<long long>(c.loaded.mesh.T.rows()), c.H.count(), o.method.c_str(),
                c.seconds, c.loaded.seconds, c.report.iterations, c.report.kkt_residual,
                c.cpuSeconds);
  std::cerr << buf;
}

int weightsCommand(int argc, char** argv) {
  Options o;
  const int rc = parse(argc, argv, false, o);
  if (rc >= 0) return rc;
  deform::WeightFormat fmt = deform::WeightFormat::Lbs;
  if (o.format == "dmat" ||
      (o.format.empty() && o.out.size() > 5 && o.out.compare(o.out.size() - 5, 5, ".dmat") == 0))
    fmt = deform::WeightFormat::Dmat;
  else if (o.format == "plain")
    fmt = deform::WeightFormat::Plain;
  Computed c;
  const int crc = computeWeights(o, c);
  if (crc >= 0) return crc;
  std::string error;
  if (!deform::writeWeights(o.out, c.loaded.mesh.V, c.W, fmt, error)) {
    std::cerr << "scadform: " << error << "\n";
    return 1;
  }
  printSummary("weights", o, c);
  return 0;
}

int deformCommand(int argc, char** argv) {
  Options o;
  const int rc = parse(argc, argv, true, o);
  if (rc >= 0) return rc;
  // read the handles and the pose first: a bad pose should not cost a BBW solve
  deform::Handles H;
  std::string error;
  if (!deform::readHandles(o.handlesPath, H, error)) {
    std::cerr << "scadform: " << error << "\n";
    return 2;
  }
  deform::Pose pose;
  if (!deform::readPose(o.posePath, H.count(), pose, error)) {
    std::cerr << "scadform: " << error << "\n";
    return 2;
  }
  Computed c;
  const int crc = computeWeights(o, c);
  if (crc >= 0) return crc;
  const Eigen::MatrixXd A = deform::lbsMatrix(c.loaded.mesh.V, c.W);  // precompute
  deform::TetMesh out = c.loaded.mesh;
  out.V = deform::applyPose(A, pose);  // per pose: one product
  if (!deform::writeTetMesh(o.out, out, error)) {
    std::cerr << "scadform: " << error << "\n";
    return 1;
  }
  printSummary("deform", o, c);
  return 0;
}

const Command kWeights("weights", weightsCommand);
const Command kDeform("deform", deformCommand);

}  // namespace
}  // namespace scadform
