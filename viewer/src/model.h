// What the viewer shows and computes, without any OpenGL: the tet mesh of the loaded model, its
// boundary surface, the handles, and the weights for them. Everything here may run on the
// worker thread.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

#include "deform/deform.h"

namespace viewer {

/// A line for the console pane (interpreter output, geometry diagnostics, errors).
struct ConsoleLine {
  enum class Kind { Info, Echo, Warning, Error } kind = Kind::Info;
  std::string text;
};

struct Model {
  deform::TetMesh tets;  ///< V #V by 3, T #T by 4
  Eigen::MatrixXi F;     ///< boundary faces, indices into tets.V
  std::string source;    ///< the file it came from
  double seconds = 0;    ///< time spent loading/rendering/meshing
  bool valid() const { return tets.V.rows() > 0 && tets.T.rows() > 0; }
};

/// Loads any viewer input: `.scad` is evaluated and rendered through the interpreter and csg/
/// (with `defines` as -D name=value), then tetrahedralized by TetGen; every other kind goes
/// through deform::loadTetMeshInput (STL/OFF/OBJ -> TetGen, .mesh, .node/.ele, .vtk, voxel file).
/// Coarse surfaces (fewer than deform::kRefineBelowVertices vertices) are meshed with
/// deform::refinedSwitches() so the weights are smooth (deform::TetgenOptions::refineCoarse),
/// with the `handles` positions inserted as vertices.
bool loadModel(const std::string& path, const std::vector<std::string>& defines,
               const deform::Handles& handles, Model& model, std::vector<ConsoleLine>& console,
               std::string& error);

/// Point handles at rest positions (the viewer creates point handles only; a loaded file may
/// also hold bones, which are kept).
struct HandleSet {
  deform::Handles h;
  int count() const { return h.count(); }
  void add(const Eigen::Vector3d& p);
  void remove(int j);  ///< point handles only
  /// A key identifying positions and structure, for the weight cache.
  std::string key() const;
};

/// Writes `path` through the temporary `path + tmpSuffix`: `write(tmp)` creates it (false when it
/// could not), then it is renamed onto `path`. On failure the temporary is removed and `error`
/// is "PATH: " followed by `writeFailure` (a failed write) or the rename's reason.
bool writeViaTemporary(const std::string& path, const std::string& tmpSuffix,
                       const std::function<bool(const std::string& tmp)>& write,
                       const char* writeFailure, std::string& error);

/// Writes handles in the homework's one-line format (temporary + rename).
bool writeHandles(const std::string& path, const deform::Handles& h, std::string& error);

/// Moves every handle position of `h` onto its nearest vertex of V. Returns the largest move.
double snapHandlesToVertices(const Eigen::MatrixXd& V, deform::Handles& h);

struct WeightSettings {
  std::string method = "bbw";  ///< nearest | linear | bbw
  bool bounds = true, normalize = true;
  std::string key() const;
};

/// Computes #V by #handles weights for the model; `report` says what the solver did.
bool computeWeights(const Model& model, const deform::Handles& h, const WeightSettings& s,
                    Eigen::MatrixXd& W, std::string& report, std::string& error);

}  // namespace viewer
