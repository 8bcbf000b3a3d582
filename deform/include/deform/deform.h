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
/// Checks that S is a closed, edge- and vertex-manifold, consistently oriented triangle surface.
bool checkClosedManifold(const TriSurface& S, std::string& error);
/// CGAL's self-intersection test. Returns false and a message naming a pair of faces when the
/// surface intersects itself.
bool checkNoSelfIntersection(const TriSurface& S, std::string& error);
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
};

/// Tetrahedralize a closed surface with TetGen after cleaning and checking it (cleanSurface,
/// checkClosedManifold, checkNoSelfIntersection, simplifySurface when too large). Handle
/// positions and bone samples are inserted as vertices. The (cleaned) surface vertices are the
/// first `surfaceVertexCount` rows of M.V (checked after the run).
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
};

/// The loaded mesh and where the handles are.
struct LoadedInput {
  TetMesh mesh;
  HandleVertices handles;
  bool handlesInserted = false;  ///< true on the TetGen route (distance is then 0)
  int surfaceVertexCount = 0;    ///< TetGen route: rows of the input surface
  std::vector<std::string> notes;  ///< for stderr (simplified, snapped handles, ...)
  double seconds = 0;              ///< time spent loading and meshing
};

/// The one input loader of the deform subcommands (tetra, weights, deform, view).
/// Returns false with a message ("file:line: what" where there is a line) on failure.
bool loadTetMeshInput(const InputSpec& in, LoadedInput& out, std::string& error);


// ===== Operators, weights, LBS, handle/pose/weight files (section owned by the weights engineer) =====

}  // namespace deform
