#include "deform_input.h"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <iostream>

#include "csg/csg.h"
#include "interpreter/interpreter.h"

namespace scadform {
namespace {

bool isScad(const std::string& path) {
  if (path.size() < 5) return false;
  std::string ext = path.substr(path.size() - 5);
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".scad";
}

bool renderScad(const std::string& path, deform::TriSurface& S, std::string& error,
                bool& unreadable) {
  scad::RunOptions options;
  options.file = path;
  scad::RunResult run = scad::run(
      options, [](scad::Severity, const std::string& line) { std::cerr << line << "\n"; });
  if (!run.parsed || run.exitCode != 0 || !run.root) {
    error = path + ": cannot evaluate the model (see the messages above)";
    unreadable = true;
    return false;
  }
  unreadable = false;
  if (run.evaluationError) {
    error = path + ": evaluation stopped with an error";
    return false;
  }
  csg::RenderResult r =
      csg::render(*run.root, [](const std::string& line) { std::cerr << line << "\n"; });
  if (r.status != 0) {
    error = path + ": " + (r.error.empty() ? std::string("rendering failed") : r.error);
    return false;
  }
  if (r.dimension != 3 || r.mesh.triangles.empty()) {
    error = path + ": the model is not a 3D solid" +
            (r.dimension == 2 ? " (it is 2D)" : " (it is empty)");
    return false;
  }
  S.V.resize(r.mesh.vertices.size(), 3);
  for (size_t i = 0; i < r.mesh.vertices.size(); ++i)
    for (int c = 0; c < 3; ++c) S.V(i, c) = r.mesh.vertices[i][c];
  S.F.resize(r.mesh.triangles.size(), 3);
  for (size_t f = 0; f < r.mesh.triangles.size(); ++f)
    for (int c = 0; c < 3; ++c) S.F(f, c) = r.mesh.triangles[f][c];
  return true;
}

}  // namespace

bool loadSurfaceInput(const std::string& path, deform::TriSurface& S, std::string& error,
                      bool& unreadable) {
  if (isScad(path)) return renderScad(path, S, error, unreadable);
  unreadable = true;
  if (!deform::readSurface(path, S, error)) return false;
  unreadable = false;
  return true;
}

bool loadDeformInput(const deform::InputSpec& in, deform::LoadedInput& out, std::string& error) {
  if (!isScad(in.path)) return deform::loadTetMeshInput(in, out, error);
  deform::TriSurface S;
  bool unreadable = true;
  if (!renderScad(in.path, S, error, unreadable)) {
    out = deform::LoadedInput();
    out.unreadable = unreadable;
    return false;
  }
  deform::InputSpec spec = in;
  spec.surface = &S;
  return deform::loadTetMeshInput(spec, out, error);
}

int usage(const char* text, const std::string& problem) {
  std::cerr << "scadform: " << problem << "\n" << text;
  return 2;
}

bool parseNumber(const std::string& s, double& v) {
  char* end = nullptr;
  v = std::strtod(s.c_str(), &end);
  return !s.empty() && end == s.c_str() + s.size() && std::isfinite(v);
}

bool parseInteger(const std::string& s, long& v) {
  char* end = nullptr;
  v = std::strtol(s.c_str(), &end, 10);
  return !s.empty() && end == s.c_str() + s.size();
}

bool optionValue(int argc, char** argv, int& i, std::string& v) {
  if (i + 1 >= argc) return false;
  v = argv[++i];
  return true;
}

int parseInputOption(int argc, char** argv, int& i, const char* usageText, deform::InputSpec& in) {
  const std::string a = argv[i];
  auto value = [&](std::string& v) { return optionValue(argc, argv, i, v); };
  std::string v;
  long n;
  if (a == "--vertices") {
    if (!value(in.verticesPath)) return usage(usageText, "--vertices needs a file name");
  } else if (a == "--tets") {
    if (!value(in.tetsPath)) return usage(usageText, "--tets needs a file name");
  } else if (a == "--switches") {
    if (!value(in.tetgen.switches)) return usage(usageText, "--switches needs a value");
  } else if (a == "--refine") {
    in.tetgen.refineCoarse = true;
  } else if (a == "--max-faces") {
    if (!value(v) || !parseInteger(v, n) || n < 0 || n > 100000000)
      return usage(usageText, "--max-faces needs a non-negative integer (0: never simplify)");
    in.tetgen.maxFaces = static_cast<int>(n);
  } else if (a == "--voxel-split") {
    if (!value(v) || !parseInteger(v, n) || (n != 5 && n != 6))
      return usage(usageText, "--voxel-split must be 5 or 6");
    in.voxelSplit = static_cast<int>(n);
  } else if (a == "--voxel") {
    if (!value(v) || !parseNumber(v, in.voxelDx) || !(in.voxelDx > 0))
      return usage(usageText, "--voxel needs a positive voxel size");
  } else {
    return -1;
  }
  return 0;
}

deform::HandleGeometry geometryOf(const deform::Handles& H) {
  std::vector<int> map(H.C.rows(), -1), rows;
  auto use = [&](int c) {
    if (map[c] < 0) {
      map[c] = static_cast<int>(rows.size());
      rows.push_back(c);
    }
    return map[c];
  };
  deform::HandleGeometry G;
  for (int i = 0; i < H.P.size(); ++i) use(H.P(i));
  G.B.resize(H.BE.rows(), 2);
  for (int b = 0; b < H.BE.rows(); ++b) {
    G.B(b, 0) = use(H.BE(b, 0));
    G.B(b, 1) = use(H.BE(b, 1));
  }
  G.P.resize(rows.size(), 3);
  for (size_t r = 0; r < rows.size(); ++r) G.P.row(r) = H.C.row(rows[r]);
  return G;
}

}  // namespace scadform
