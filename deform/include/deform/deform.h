// deform: tetrahedral meshes, skinning weights (nearest, linear, bounded biharmonic) and
// linear blend skinning. Works on plain Eigen matrices; never sees the interpreter or CGAL
// types.
//
// Shapes follow libigl's conventions: V  #V by 3 vertex positions, T  #T by 4 tetrahedra
// (zero-based vertex indices), F  #F by 3 triangles, W  #V by #handles weights.
#pragma once

#include <Eigen/Core>
#include <Eigen/Sparse>
#include <string>
#include <vector>

namespace deform {

// ===== Tet meshes: TetGen, voxel grids, mesh files (section owned by the meshing engineer) =====

/// A tetrahedral mesh. Tets are positively oriented (signed volume > 0) for meshes made here.
struct TetMesh {
  Eigen::MatrixXd V;  ///< #V by 3 vertex positions
  Eigen::MatrixXi T;  ///< #T by 4 zero-based vertex indices
};

/// An indexed triangle surface (closed for meshing; outward orientation when made here).
struct TriSurface {
  Eigen::MatrixXd V;  ///< #V by 3 vertex positions
  Eigen::MatrixXi F;  ///< #F by 3 zero-based vertex indices
};

/// A voxel grid as the homework's assignment 2 writes it: voxel (i,j,k) spans
/// [origin + dx*(i,j,k), origin + dx*(i+1,j+1,k+1)].
struct VoxelGrid {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  double dx = 1;
  int nx = 0, ny = 0, nz = 0;
  std::vector<char> filled;  ///< nx*ny*nz flags, index (i*ny + j)*nz + k
  bool at(int i, int j, int k) const { return filled[(size_t(i) * ny + j) * nz + k] != 0; }
  int filledCount() const;
};

// --- Readers. Each returns false and sets `error` ("file:line: what") on failure; never throws.

/// Triangle surface from .stl (ASCII or binary), .off or .obj (polygons fan-triangulated),
/// picked by extension. Vertices are returned as in the file (not merged).
bool readSurface(const std::string& path, TriSurface& S, std::string& error);
/// Tet mesh from .mesh (Medit), .node/.ele (TetGen; either name given, the other is found
/// beside it) or .vtk (legacy ASCII unstructured grid of tetrahedra), by extension.
bool readTetMesh(const std::string& path, TetMesh& M, std::string& error);
/// The vertex/tet text pair: n lines of `x y z`, m lines of four zero-based indices.
bool readTetMeshText(const std::string& verticesPath, const std::string& tetsPath, TetMesh& M,
                     std::string& error);
/// Homework voxel_info.txt (padded assignment-2 files and the hand-written cube file).
bool readVoxelGrid(const std::string& path, VoxelGrid& G, std::string& error);

// --- Writers. Write to a temporary beside `path` and rename; "-" writes to stdout.

/// By extension: .mesh, .node (also writes .ele beside it), .ele, .vtk; .stl/.off/.obj write the
/// boundary surface (boundaryFaces). A pair `V.txt` is not chosen by extension: use
/// writeTetMeshText.
bool writeTetMesh(const std::string& path, const TetMesh& M, std::string& error);
bool writeTetMeshText(const std::string& verticesPath, const std::string& tetsPath,
                      const TetMesh& M, std::string& error);
/// .stl (ASCII), .off or .obj by extension.
bool writeSurface(const std::string& path, const TriSurface& S, std::string& error);
/// The homework's padded format (re-readable by readVoxelGrid and by the homework loader).
bool writeVoxelGrid(const std::string& path, const VoxelGrid& G, std::string& error);

// --- Mesh operations.

/// Faces of T not shared by two tets, oriented outward for positively oriented tets.
/// @param[out] F  #F by 3 indices into the tet mesh's V
Eigen::MatrixXi boundaryFaces(const Eigen::MatrixXi& T);
/// The boundary surface as a compact TriSurface (unreferenced vertices dropped).
TriSurface boundarySurface(const TetMesh& M);
/// Signed volume of each tet (#T).
Eigen::VectorXd tetVolumes(const TetMesh& M);
/// Volume enclosed by a closed surface (signed: positive when outward oriented).
double enclosedVolume(const TriSurface& S);

/// Merge vertices with identical coordinates, drop unreferenced ones and degenerate faces
/// (two equal corners). `oldToNew` (optional) maps input vertex rows to output rows (-1: dropped).
TriSurface cleanSurface(const TriSurface& S, std::vector<int>* oldToNew = nullptr);
/// Merges vertices closer than `tolerance` (each onto the lowest-numbered one), then cleans as
/// cleanSurface. `merged` counts the vertices that went away.
TriSurface mergeCloseVertices(const TriSurface& S, double tolerance, int& merged);
/// Checks that S is a closed, edge- and vertex-manifold, consistently oriented triangle surface.
bool checkClosedManifold(const TriSurface& S, std::string& error);
/// Removes zero-area triangles (collinear corners, as openscad's output has) with CGAL's
/// repair (edge collapses and flips); S must be closed and manifold. `removed` counts the
/// degenerate triangles found (0: out = S). Surviving vertices keep their order.
bool repairDegenerateFaces(const TriSurface& S, TriSurface& out, int& removed, std::string& error);
/// Cleaning and every check before meshing a surface: cleanSurface, mergeCloseVertices (1e-8
/// of the bounding-box diagonal), checkClosedManifold,
/// repairDegenerateFaces, simplifySurface (when maxFaces > 0 and the surface is larger),
/// checkNoSelfIntersection, outward orientation. Adds what it changed to `notes`.
bool prepareSurface(const TriSurface& S, int maxFaces, TriSurface& out,
                    std::vector<std::string>& notes, std::string& error);
/// CGAL's self-intersection test. Returns false and a message naming a pair of faces when the
/// surface intersects itself.
bool checkNoSelfIntersection(const TriSurface& S, std::string& error);
/// Exact (CGAL) side of a closed surface for each point: 1 inside, 0 on the surface, -1 outside.
std::vector<int> classifyPoints(const TriSurface& S, const Eigen::MatrixXd& P);
/// CGAL edge-collapse simplification to at most `maxFaces` triangles (S must be closed).
bool simplifySurface(const TriSurface& S, int maxFaces, TriSurface& out, std::string& error);

/// Hexahedra of the filled voxels -> tets. split 5: the homework's five tets per voxel and its
/// vertex numbering (not conforming across neighbours). split 6: Kuhn/Freudenthal six tets
/// around each voxel's (i,j,k)-(i+1,j+1,k+1) diagonal, conforming. Grid vertices are shared.
bool voxelsToTets(const VoxelGrid& G, int split, TetMesh& M, std::string& error);
/// Fill a closed surface: voxel filled when its center is inside (exact CGAL test). The grid is
/// the bounding box padded by one voxel on every side.
bool voxelizeSurface(const TriSurface& S, double dx, VoxelGrid& G, std::string& error);

/// Points to make mesh vertices: handle positions plus bone segments between them.
struct HandleGeometry {
  Eigen::MatrixXd P;  ///< #P by 3 handle positions (the handles file's first matrix)
  Eigen::MatrixXi B;  ///< #B by 2 bone edges, rows of P (may be empty)
};

/// Where the handles ended up in a mesh.
struct HandleVertices {
  Eigen::VectorXi vertex;    ///< #P: vertex index of each handle position
  Eigen::VectorXd distance;  ///< #P: distance from the handle to that vertex (0 when inserted)
  std::vector<std::vector<int>> bone;  ///< #B: vertices on each bone, ordered from B(b,0) to B(b,1)
};

struct TetgenOptions {
  std::string switches = "pq1.414Y";  ///< TetGen switches; Q and z are always added
  int maxFaces = 10000;               ///< simplify larger surfaces first (<= 0: never)
  double boneSpacing = 0;  ///< spacing of bone sample points; 0: the surface's mean edge length
  /// --refine (loadTetMeshInput, and the viewer always): a surface with fewer than
  /// kRefineBelowVertices vertices is meshed with refinedSwitches() instead of `switches`
  /// (falling back to `switches` if TetGen fails), so that a coarse solid (a cube has 8
  /// vertices) gets enough vertices on its boundary and inside to bend.
  bool refineCoarse = false;
};

/// Surfaces with fewer vertices than this are refined by TetgenOptions::refineCoarse; denser
/// ones already give enough tets (refining tyra gave 40,000 vertices and minutes of BBW).
constexpr int kRefineBelowVertices = 2000;
/// refinedSwitches() aims at about this many tets over the bounding box.
constexpr double kRefineTargetTets = 3000;

/// TetGen switches for a coarse surface with vertices V: quality bound and a volume bound of
/// the bounding box's volume / kRefineTargetTets, without Y (in TetGen 1.5, Y also stops the
/// interior refinement of a surface as coarse as a cube's).
std::string refinedSwitches(const Eigen::MatrixXd& V);

/// Tetrahedralize a closed surface with TetGen after cleaning and checking it (cleanSurface,
/// checkClosedManifold, checkNoSelfIntersection, simplifySurface when too large). Handle
/// positions and bone samples are inserted as vertices: inside the solid as TetGen input
/// points; on the surface (within 1e-7 of the bounding-box diagonal) by splitting the triangle
/// or edge they lie on, at the handle's own coordinates; outside is an error naming the handle.
/// The (cleaned, possibly simplified) surface vertices are the first `surfaceVertexCount` rows
/// of M.V (checked after the run); inserted points follow.
/// @param[out] notes  things the caller should print on stderr (e.g. simplification done)
bool tetrahedralizeSurface(const TriSurface& S, const HandleGeometry& H, const TetgenOptions& opt,
                           TetMesh& M, HandleVertices& hv, int& surfaceVertexCount,
                           std::vector<std::string>& notes, std::string& error);

/// Nearest-vertex handle placement on an existing mesh (voxel and fixed meshes): each handle
/// maps to its nearest vertex; bone b gets the vertices within `boneTolerance` of its segment.
HandleVertices snapHandles(const TetMesh& M, const HandleGeometry& H, double boneTolerance);

/// What a deform subcommand was given as IN.
struct InputSpec {
  std::string path;          ///< IN (.stl/.off/.obj/.mesh/.node/.ele/.vtk/voxel_info.txt/.scad)
  std::string verticesPath;  ///< --vertices V.txt (with tetsPath, instead of path)
  std::string tetsPath;      ///< --tets T.txt
  TetgenOptions tetgen;      ///< --switches, --max-faces
  int voxelSplit = 6;        ///< --voxel-split 5|6
  double voxelDx = 0;        ///< --voxel D: voxelize a surface first (0: TetGen route)
  HandleGeometry handles;    ///< handles to insert (TetGen) or snap (other routes)
  /// A surface already in memory (e.g. a .scad rendered by the CLI through csg/), used instead
  /// of reading `path`; `path` then only names it in messages.
  const TriSurface* surface = nullptr;
};

/// The loaded mesh and where the handles are.
struct LoadedInput {
  TetMesh mesh;
  HandleVertices handles;
  bool handlesInserted = false;    ///< true on the TetGen route (distance is then 0)
  int surfaceVertexCount = 0;      ///< TetGen route: rows of the input surface
  std::vector<std::string> notes;  ///< for stderr (simplified, snapped handles, ...)
  double seconds = 0;              ///< time spent loading and meshing
  /// On failure: true when the input could not be read or the command line was inconsistent
  /// (exit code 2), false when it was read but could not be meshed (exit code 1).
  bool unreadable = false;
};

/// The one input loader of the deform subcommands (tetra, weights, deform, view).
/// Returns false with a message ("file:line: what" where there is a line) on failure.
/// `.scad` input needs the interpreter and csg/, which deform/ does not see: CLI commands call
/// scadform::loadDeformInput (cli/deform_input.h), which renders it and then calls this.
bool loadTetMeshInput(const InputSpec& in, LoadedInput& out, std::string& error);

// ===== Operators, weights, LBS, handle/pose/weight files (the weights engineer's section) =====

// --- Operators (deform/src/cotangent_laplacian.cpp, mass_matrix.cpp) ---
// Sign convention (as libigl): L is negative semidefinite, L_ij >= 0 off the diagonal for
// well-shaped elements, L_ii = -sum_j L_ij, so L * constant = 0.

/// Cotangent Laplacian of a tet mesh (Ele #T by 4) or a triangle mesh (Ele #F by 3).
/// Tets: L_ij = sum over tets containing edge ij of (1/6) l_kl cot(theta_kl) (kl the opposite
/// edge, theta_kl its dihedral angle); triangles: L_ij = (cot a + cot b) / 2. Both computed from
/// squared edge lengths only.
/// @param[in] V  #V by 3 vertex positions
/// @param[in] Ele  #Ele by 4 (tets) or by 3 (triangles) zero-based vertex indices
/// @return #V by #V symmetric sparse matrix (empty 0x0 when Ele has another column count)
Eigen::SparseMatrix<double> cotangentLaplacian(const Eigen::MatrixXd& V,
                                               const Eigen::MatrixXi& Ele);

/// Lumped barycentric mass: M_ii = sum over elements containing i of |element| / (3 or 4).
/// @return #V by #V diagonal sparse matrix; its entries sum to the mesh volume (area).
Eigen::SparseMatrix<double> massMatrix(const Eigen::MatrixXd& V, const Eigen::MatrixXi& Ele);

/// Bilaplacian Q = L M^-1 L (symmetric positive semidefinite, with L as above).
Eigen::SparseMatrix<double> bilaplacian(const Eigen::SparseMatrix<double>& L,
                                        const Eigen::SparseMatrix<double>& M);

// --- Handles (deform/src/handles_io.cpp, handle_constraints.cpp) ---

/// The homework's handles file. Weight columns are ordered point handles first (in the order of
/// P), then bone edges (in the order of BE), as libigl's bbw.
struct Handles {
  Eigen::MatrixXd C;   ///< #C by 3 handle positions
  Eigen::VectorXi P;   ///< #P indices into C: point handles
  Eigen::MatrixXi BE;  ///< #BE by 2 indices into C: bone (segment) handles
  Eigen::MatrixXi CE;  ///< #CE by 2 indices into C: cage edges (not supported by the weights)
  int count() const { return static_cast<int>(P.size() + BE.rows()); }
  /// "point handle 2 at (x, y, z)" / "bone handle 3 (points 0-2)", for messages.
  std::string describe(int j) const;
};

/// Parses a handles file (one line: C as `rows 3 values...`, P as `size values...`, BE and CE as
/// `rows 2 values...`). Returns false with a message naming the file (and the problem) on bad
/// input: short, non-numeric, non-integer or out-of-range indices, a wrong column count.
bool readHandles(const std::string& path, Handles& H, std::string& error);
bool parseHandles(const std::string& text, const std::string& name, Handles& H, std::string& error);

/// How handles become constraints on mesh vertices.
struct HandleRule {
  /// < 0 (default): every handle must lie on the mesh: a point handle is its nearest vertex and
  ///   must be within snap_tolerance of it (an error names the handle otherwise); a bone constrains
  ///   every vertex within snap_tolerance of its segment (its end points must be on the mesh).
  /// >= 0: the homework's rule: a handle constrains exactly the vertices within this distance
  ///   of it (point) or of its segment (bone); a handle that constrains none is a warning and
  ///   its weight column is left free (all zero for BBW).
  double tolerance = -1.0;
  /// Default snapping tolerance, relative to the bounding-box diagonal of V.
  double snap_relative = 1e-6;
  /// When >= 0, the default rule's absolute snapping tolerance instead (used for voxel and fixed
  /// meshes, which cannot take the handles as new vertices).
  double snap_distance = -1.0;
};

/// Fixed values for the weight solve.
struct HandleConstraints {
  Eigen::VectorXi b;                  ///< #b constrained vertex indices (sorted, unique)
  Eigen::MatrixXd bc;                 ///< #b by #handles: bc(i, j) = 1 when b(i) belongs to j
  std::vector<int> owner;             ///< #b: the handle constraining b(i)
  std::vector<std::string> warnings;  ///< e.g. a handle that constrains no vertex
};

/// @return false with a message naming the handle when a handle is off the mesh, two handles claim
/// the same vertex, there are cage edges, or there are no handles at all.
bool handleConstraints(const Eigen::MatrixXd& V, const Handles& H, const HandleRule& rule,
                       HandleConstraints& out, std::string& error);

// --- Weights (deform/src/weights.cpp, bbw.cpp, qp_solver.cpp) ---

/// Nearest handle: W(i, j) = 1 for the handle closest to V(i) (point or segment distance).
/// @return #V by #handles, rows sum to 1; constrained vertices get their own handle.
Eigen::MatrixXd nearestWeights(const Eigen::MatrixXd& V, const Handles& H,
                               const HandleConstraints& hc);

/// Linear (inverse distance): w_j(p) = 1 / dist(p, H_j) (the homework's eq. 2), exactly delta on
/// constrained vertices, rows normalized unless normalize is false.
Eigen::MatrixXd linearWeights(const Eigen::MatrixXd& V, const Handles& H,
                              const HandleConstraints& hc, bool normalize = true);

/// Outcome of a solve; never "ok" unless the KKT test passed.
struct SolveReport {
  bool ok = false;
  std::string message;        ///< what failed, or which algorithm converged how
  int iterations = 0;         ///< total over handles (factorizations after the first)
  int max_iterations = 0;     ///< largest per handle
  double kkt_residual = 0.0;  ///< largest relative KKT residual over handles
  double seconds = 0.0;
  std::vector<int> handle_iterations;
  std::vector<double> handle_residuals;
};

struct BBWOptions {
  bool bounds = true;         ///< 0 <= w <= 1 (false: the homework's question 3.1)
  bool normalize = true;      ///< rows sum to 1 afterwards (false: question 3.2)
  double tolerance = 1e-8;    ///< relative KKT tolerance
  int max_iterations = 1000;  ///< active-set + interior-point steps per handle
  int threads = 0;            ///< 0: std::thread::hardware_concurrency()
  /// Active-set damping of the QP solver (qp_solver.h, BoxQPOptions::addFraction); 0 is plain
  /// primal-dual active set. Any value gives the same solution, at a different cost.
  double add_fraction = 0.7;
  /// At most this many active-set additions in a solve's first step, adapted per step
  /// (BoxQPOptions::addCap); 0: no limit. Any value gives the same solution, at a different cost.
  int add_cap = 4;
  /// true: solve each handle by the interior point method followed by an active-set polish
  /// instead of the active-set method (an independent path to the same minimizer).
  bool interior_point = false;
};

/// Bounded biharmonic weights: for each handle j, minimize 1/2 w' Q w with w(b) = bc(:, j) and
/// (with bounds) 0 <= w <= 1, Q = L M^-1 L; then normalize rows.
/// @param[in] V  #V by 3, @param[in] T  #T by 4 tets (or #F by 3 triangles)
/// @param[out] W  #V by #handles
bool bbwWeights(const Eigen::MatrixXd& V, const Eigen::MatrixXi& T, const HandleConstraints& hc,
                const BBWOptions& opt, Eigen::MatrixXd& W, SolveReport& report);

/// Divides each row by its sum (rows summing to ~0 are left unchanged).
void normalizeRows(Eigen::MatrixXd& W);

// --- Linear blend skinning (deform/src/lbs.cpp, pose_io.cpp) ---

/// The LBS matrix (the homework's): #V by 4*#handles, columns 4j..4j+3 of row i are
/// W(i,j) * (x_i, y_i, z_i, 1). Then V' = lbsMatrix * [T_0'; T_1'; ...] (#V by 3).
Eigen::MatrixXd lbsMatrix(const Eigen::MatrixXd& V, const Eigen::MatrixXd& W);

/// Recovers W from an LBS matrix (its every fourth column).
Eigen::MatrixXd weightsFromLbs(const Eigen::MatrixXd& A);

/// A pose: one affine 3 by 4 transform per handle, stacked as 4*#handles by 3 (T_j transposed),
/// so that the deformed vertices are lbsMatrix(V, W) * pose (one dense product per pose).
using Pose = Eigen::MatrixXd;

/// The identity pose for h handles.
Pose identityPose(int h);

/// Applies a pose: V' = A * pose with A = lbsMatrix(V, W).
Eigen::MatrixXd applyPose(const Eigen::MatrixXd& A, const Pose& pose);

/// Pose file (deform/README.md): per handle, in handle order, either 3 numbers (a translation) or
/// 12 numbers (a 3 by 4 matrix, row-major); '#' starts a comment; one handle per line. Returns
/// false with file and line in the message, or when the handle count is not `handles`.
bool readPose(const std::string& path, int handles, Pose& pose, std::string& error);
bool parsePose(const std::string& text, const std::string& name, int handles, Pose& pose,
               std::string& error);

// --- Weight files (deform/src/weights_io.cpp) ---

enum class WeightFormat { Lbs, Dmat, Plain };

/// Writes W (#V by #handles) via a temporary file and a rename: `lbs` the LBS matrix (needs V),
/// `dmat` libigl's text dmat ("cols rows" then column-major values), `plain` one row per vertex.
bool writeWeights(const std::string& path, const Eigen::MatrixXd& V, const Eigen::MatrixXd& W,
                  WeightFormat format, std::string& error);

/// Reads weights written by writeWeights (format detected: a dmat header line of two integers,
/// otherwise a whitespace table; a table with 4*h columns whose every fourth block matches V is
/// taken as an LBS matrix). expect_rows/expect_handles < 0 skip the checks.
bool readWeights(const std::string& path, const Eigen::MatrixXd& V, int expect_handles,
                 Eigen::MatrixXd& W, std::string& error);

/// Reads a whitespace-separated numeric table (any column count, all rows equal), used for
/// reference LBS matrices. Returns false with file and line on bad input.
bool readTable(const std::string& path, Eigen::MatrixXd& A, std::string& error);

}  // namespace deform
