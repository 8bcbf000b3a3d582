#include "model.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "csg/csg.h"
#include "interpreter/interpreter.h"

namespace viewer {
namespace {

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

ConsoleLine::Kind kindOf(const std::string& line) {
  if (line.rfind("ECHO:", 0) == 0) return ConsoleLine::Kind::Echo;
  if (line.rfind("WARNING:", 0) == 0 || line.rfind("DEPRECATED:", 0) == 0)
    return ConsoleLine::Kind::Warning;
  if (line.rfind("ERROR:", 0) == 0) return ConsoleLine::Kind::Error;
  return ConsoleLine::Kind::Info;
}

bool loadScad(const std::string& path, const std::vector<std::string>& defines,
              deform::TriSurface& surface, std::vector<ConsoleLine>& console, std::string& error) {
  scad::RunOptions options;
  options.file = path;
  options.defines = defines;
  auto sink = [&](scad::Severity, const std::string& line) {
    console.push_back({kindOf(line), line});
  };
  scad::RunResult run = scad::run(options, sink);
  if (run.exitCode != 0 || !run.root) {
    error = path + ": evaluation failed (see the console)";
    return false;
  }
  csg::RenderResult geometry = csg::render(*run.root, [&](const std::string& line) {
    console.push_back({kindOf(line), line});
  });
  if (geometry.status != 0) {
    error = path + ": " + (geometry.error.empty() ? "geometry error" : geometry.error);
    return false;
  }
  if (geometry.dimension != 3 || geometry.mesh.triangles.empty()) {
    error = path + ": the model has no 3D solid to deform";
    return false;
  }
  const csg::Mesh& m = geometry.mesh;
  surface.V.resize(static_cast<int>(m.vertices.size()), 3);
  for (size_t i = 0; i < m.vertices.size(); ++i)
    for (int c = 0; c < 3; ++c) surface.V(static_cast<int>(i), c) = m.vertices[i][c];
  surface.F.resize(static_cast<int>(m.triangles.size()), 3);
  for (size_t i = 0; i < m.triangles.size(); ++i)
    for (int c = 0; c < 3; ++c) surface.F(static_cast<int>(i), c) = m.triangles[i][c];
  return true;
}

deform::HandleGeometry geometryOf(const deform::Handles& h) {
  deform::HandleGeometry g;
  g.P = h.C;
  g.B = h.BE;
  if (g.B.cols() != 2) g.B.resize(0, 2);
  return g;
}

}  // namespace

bool loadModel(const std::string& path, const std::vector<std::string>& defines,
               const deform::Handles& handles, Model& model, std::vector<ConsoleLine>& console,
               std::string& error) {
  const auto start = std::chrono::steady_clock::now();
  Model result;
  result.source = path;
  deform::InputSpec in;
  in.path = path;
  in.handles = geometryOf(handles);
  deform::TriSurface surface;
  const bool isScad = endsWith(path, ".scad");
  if (isScad) {
    if (!loadScad(path, defines, surface, console, error)) return false;
    in.surface = &surface;
  } else if (endsWith(path, ".stl") || endsWith(path, ".off") || endsWith(path, ".obj")) {
    if (!deform::readSurface(path, surface, error)) return false;
  }
  // A coarse surface (a bar, a plate) is refined, or TetGen's defaults would give it a handful
  // of vertices (deform::TetgenOptions::refineCoarse, which falls back to the defaults when
  // TetGen fails without its Y switch).
  in.tetgen.refineCoarse = true;
  deform::LoadedInput loaded;
  if (!deform::loadTetMeshInput(in, loaded, error)) return false;
  for (const std::string& n : loaded.notes) console.push_back({ConsoleLine::Kind::Info, n});
  result.tets = std::move(loaded.mesh);
  result.F = deform::boundaryFaces(result.tets.T);
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::ostringstream msg;
  msg << "loaded " << path << ": " << result.tets.V.rows() << " vertices, " << result.tets.T.rows()
      << " tets, " << result.F.rows() << " surface triangles in " << result.seconds << " s";
  console.push_back({ConsoleLine::Kind::Info, msg.str()});
  model = std::move(result);
  return true;
}

void HandleSet::add(const Eigen::Vector3d& p) {
  const int n = static_cast<int>(h.C.rows());
  h.C.conservativeResize(n + 1, 3);
  h.C.row(n) = p.transpose();
  h.P.conservativeResize(h.P.size() + 1);
  h.P(h.P.size() - 1) = n;
  if (h.BE.cols() != 2) h.BE.resize(0, 2);
  if (h.CE.cols() != 2) h.CE.resize(0, 2);
}

void HandleSet::remove(int j) {
  if (j < 0 || j >= h.P.size()) return;
  const int row = h.P(j);
  // Drop the position row and renumber every reference to later rows.
  Eigen::MatrixXd C(h.C.rows() - 1, 3);
  for (int r = 0, o = 0; r < h.C.rows(); ++r)
    if (r != row) C.row(o++) = h.C.row(r);
  h.C = C;
  Eigen::VectorXi P(h.P.size() - 1);
  for (int i = 0, o = 0; i < h.P.size(); ++i)
    if (i != j) P(o++) = h.P(i) > row ? h.P(i) - 1 : h.P(i);
  h.P = P;
  for (Eigen::MatrixXi* E : {&h.BE, &h.CE})
    for (int r = 0; r < E->rows(); ++r)
      for (int c = 0; c < 2; ++c)
        if ((*E)(r, c) > row) --(*E)(r, c);
}

std::string HandleSet::key() const {
  std::ostringstream k;
  k.precision(17);
  k << h.C.rows() << ':';
  for (int r = 0; r < h.C.rows(); ++r)
    k << h.C(r, 0) << ',' << h.C(r, 1) << ',' << h.C(r, 2) << ';';
  k << '|' << h.P.transpose() << '|' << h.BE.rows();
  for (int r = 0; r < h.BE.rows(); ++r) k << ',' << h.BE(r, 0) << '-' << h.BE(r, 1);
  return k.str();
}

bool writeViaTemporary(const std::string& path, const std::string& tmpSuffix,
                       const std::function<bool(const std::string& tmp)>& write,
                       const char* writeFailure, std::string& error) {
  const std::string tmp = path + tmpSuffix;
  if (!write(tmp)) {
    error = path + ": " + writeFailure;
    std::remove(tmp.c_str());
    return false;
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    error = path + ": " + ec.message();
    std::remove(tmp.c_str());
    return false;
  }
  return true;
}

bool writeHandles(const std::string& path, const deform::Handles& h, std::string& error) {
  std::ostringstream out;
  out.precision(17);
  out << h.C.rows() << " 3";
  for (int r = 0; r < h.C.rows(); ++r)
    for (int c = 0; c < 3; ++c) out << ' ' << h.C(r, c);
  out << ' ' << h.P.size();
  for (int i = 0; i < h.P.size(); ++i) out << ' ' << h.P(i);
  for (const Eigen::MatrixXi* E : {&h.BE, &h.CE}) {
    out << ' ' << E->rows() << " 2";
    for (int r = 0; r < E->rows(); ++r) out << ' ' << (*E)(r, 0) << ' ' << (*E)(r, 1);
  }
  out << '\n';
  return writeViaTemporary(
      path, ".tmp",
      [&](const std::string& tmp) {
        std::ofstream f(tmp);
        return bool(f << out.str());
      },
      "cannot write", error);
}

double snapHandlesToVertices(const Eigen::MatrixXd& V, deform::Handles& h) {
  double largest = 0;
  for (int r = 0; r < h.C.rows(); ++r) {
    Eigen::Index best = 0;
    (V.rowwise() - h.C.row(r)).rowwise().squaredNorm().minCoeff(&best);
    largest = std::max(largest, (V.row(best) - h.C.row(r)).norm());
    h.C.row(r) = V.row(best);
  }
  return largest;
}

std::string WeightSettings::key() const {
  return method + (bounds ? "+b" : "-b") + (normalize ? "+n" : "-n");
}

bool computeWeights(const Model& model, const deform::Handles& h, const WeightSettings& s,
                    Eigen::MatrixXd& W, std::string& report, std::string& error) {
  if (h.count() == 0) {
    error = "no handles: add some in Create mode first";
    return false;
  }
  deform::HandleConstraints hc;
  if (!deform::handleConstraints(model.tets.V, h, deform::HandleRule(), hc, error)) return false;
  const auto start = std::chrono::steady_clock::now();
  std::ostringstream msg;
  if (s.method == "nearest") {
    W = deform::nearestWeights(model.tets.V, h, hc);
    msg << "nearest weights";
  } else if (s.method == "linear") {
    W = deform::linearWeights(model.tets.V, h, hc, s.normalize);
    msg << "linear weights";
  } else if (s.method == "bbw") {
    deform::BBWOptions opt;
    opt.bounds = s.bounds;
    opt.normalize = s.normalize;
    deform::SolveReport solve;
    if (!deform::bbwWeights(model.tets.V, model.tets.T, hc, opt, W, solve)) {
      error = "BBW: " + solve.message;
      return false;
    }
    msg << "BBW: " << solve.iterations << " iterations, KKT residual " << solve.kkt_residual;
  } else {
    error = "unknown method '" + s.method + "' (nearest, linear or bbw)";
    return false;
  }
  msg << ", " << std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()
      << " s";
  for (const std::string& w : hc.warnings) msg << "; " << w;
  report = msg.str();
  return true;
}

}  // namespace viewer
