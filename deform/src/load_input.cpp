// The one input loader shared by the deform subcommands: IN by extension (surface -> TetGen or
// voxelization, tet mesh files, voxel files, the --vertices/--tets pair), handles inserted or
// snapped, timing and notes for stderr.
#include <algorithm>
#include <chrono>
#include <sstream>

#include "deform/deform.h"
#include "io_util.h"

namespace deform {
namespace {

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// Voxel and fixed meshes cannot take new vertices: snap each handle to its nearest vertex and
// say how far it moved. Bones take the vertices within half a mean edge length of the segment.
void snapInto(const InputSpec& in, LoadedInput& out) {
  double edge = 0;
  const TetMesh& M = out.mesh;
  for (int t = 0; t < M.T.rows(); ++t) edge += (M.V.row(M.T(t, 0)) - M.V.row(M.T(t, 1))).norm();
  edge /= std::max<Eigen::Index>(1, M.T.rows());
  out.handles = snapHandles(M, in.handles, 1e-9 * edge);
  for (int i = 0; i < in.handles.P.rows(); ++i)
    if (out.handles.distance(i) > 0) {
      std::ostringstream s;
      s << "handle " << i << " snapped to vertex " << out.handles.vertex(i) << " at distance "
        << out.handles.distance(i);
      out.notes.push_back(s.str());
    }
  out.handlesInserted = false;
}

}  // namespace

bool loadTetMeshInput(const InputSpec& in, LoadedInput& out, std::string& error) {
  auto start = std::chrono::steady_clock::now();
  out = LoadedInput();
  const bool pair = !in.verticesPath.empty() || !in.tetsPath.empty();
  out.unreadable = true;  // until the input has been read
  if (pair && (in.verticesPath.empty() || in.tetsPath.empty())) {
    error = "--vertices and --tets must be given together";
    return false;
  }
  if (pair && !in.path.empty()) {
    error = "give either an input file or --vertices/--tets, not both";
    return false;
  }
  if (!pair && in.path.empty() && !in.surface) {
    error = "no input file";
    return false;
  }
  if (in.voxelSplit != 5 && in.voxelSplit != 6) {
    error = "--voxel-split must be 5 or 6";
    return false;
  }
  const std::string ext = in.surface ? ".stl" : pair ? "" : io::extension(in.path);
  const std::string name = in.path.empty() ? std::string("surface") : in.path;
  bool ok = false;
  if (pair) {
    ok = readTetMeshText(in.verticesPath, in.tetsPath, out.mesh, error);
    if (!ok) return false;
    out.unreadable = false;
    snapInto(in, out);
  } else if (ext == ".scad") {
    error = in.path +
            ": .scad input for the deform commands is not supported yet (render it to "
            ".stl first: scadform " +
            in.path + " -o model.stl)";
    return false;
  } else if (ext == ".stl" || ext == ".off" || ext == ".obj") {
    TriSurface S;
    if (in.surface)
      S = *in.surface;
    else if (!readSurface(in.path, S, error))
      return false;
    out.unreadable = false;
    if (in.voxelDx > 0) {
      TriSurface C;
      if (!prepareSurface(S, 0, C, out.notes, error)) {
        error = name + ": " + error;
        return false;
      }
      VoxelGrid G;
      if (!voxelizeSurface(C, in.voxelDx, G, error) ||
          !voxelsToTets(G, in.voxelSplit, out.mesh, error)) {
        error = name + ": " + error;
        return false;
      }
      out.notes.push_back("voxelized at dx " + std::to_string(in.voxelDx) + ": " +
                          std::to_string(G.filledCount()) + " voxels");
      snapInto(in, out);
      ok = true;
    } else {
      const bool coarse = S.V.rows() > 0 && S.V.rows() < kRefineBelowVertices;
      std::vector<TetgenOptions> attempts(1, in.tetgen);
      if (coarse && in.tetgen.refineCoarse) {
        attempts.insert(attempts.begin(), in.tetgen);
        attempts.front().switches = refinedSwitches(S.V);
      } else if (coarse && in.tetgen.switches.find('Y') != std::string::npos) {
        out.notes.push_back(name + ": the surface has only " + std::to_string(S.V.rows()) +
                            " vertices, and TetGen's Y keeps them as they are, so a "
                            "deformation can move only those: --refine meshes it finer");
      }
      for (std::size_t k = 0; k < attempts.size() && !ok; ++k) {
        std::vector<std::string> notes;
        std::string why;
        ok = tetrahedralizeSurface(S, in.handles, attempts[k], out.mesh, out.handles,
                                   out.surfaceVertexCount, notes, why);
        if (ok) {
          out.notes.insert(out.notes.end(), notes.begin(), notes.end());
          if (attempts.size() > 1 && k == 0)
            out.notes.push_back(name + ": refined with TetGen switches '" + attempts[k].switches +
                                "'");
        } else if (k + 1 < attempts.size()) {
          out.notes.push_back(name + ": meshing with '" + attempts[k].switches + "' failed (" +
                              why + "); using '" + attempts[k + 1].switches + "'");
        } else {
          error = name + ": " + why;
        }
      }
      out.handlesInserted = ok;
    }
  } else if (ext == ".mesh" || ext == ".node" || ext == ".ele" || ext == ".vtk") {
    ok = readTetMesh(in.path, out.mesh, error);
    if (!ok) return false;
    out.unreadable = false;
    snapInto(in, out);
  } else if (ext == ".txt" || endsWith(in.path, "voxel_info")) {
    VoxelGrid G;
    if (!readVoxelGrid(in.path, G, error)) return false;
    out.unreadable = false;
    ok = voxelsToTets(G, in.voxelSplit, out.mesh, error);
    if (ok) snapInto(in, out);
  } else {
    error = in.path + ": unknown input format '" + ext +
            "' (expected .stl, .off, .obj, .mesh, .node/.ele, .vtk, a voxel_info.txt, .scad, or "
            "--vertices/--tets)";
    return false;
  }
  if (!ok) return false;
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return true;
}

std::string refinedSwitches(const Eigen::MatrixXd& V) {
  if (V.rows() == 0) return "pq1.414";
  const Eigen::Vector3d extent = (V.colwise().maxCoeff() - V.colwise().minCoeff()).transpose();
  const double volume = std::max(extent.prod(), 1e-12);
  std::ostringstream s;
  s << "pq1.414a" << volume / kRefineTargetTets;
  return s.str();
}

}  // namespace deform
