// Voxels -> hexahedra -> tetrahedra.
//
// Corner numbering (the homework's): 0:(i,j,k) 1:(i,j,k+1) 2:(i,j+1,k) 3:(i,j+1,k+1)
// 4:(i+1,j,k) 5:(i+1,j,k+1) 6:(i+1,j+1,k) 7:(i+1,j+1,k+1), i.e. corner c has offsets
// (c>>2 & 1, c>>1 & 1, c & 1).
//
// split 5 is the homework's: vertices numbered by first use (filled voxels in i, j, k order,
// corners 0..7 within each), five tets per voxel. Its face diagonals alternate with no parity
// flip, so neighbouring voxels disagree on the shared face.
// split 6 is Kuhn/Freudenthal: the six tets along the 0-7 diagonal, one per permutation of the
// axes. Every face of every voxel is split along its diagonal from the lower to the upper
// corner, so neighbours agree and the mesh is conforming.
#include <Eigen/Geometry>
#include <unordered_map>

#include "deform/deform.h"

namespace deform {

bool voxelsToTets(const VoxelGrid& G, int split, TetMesh& M, std::string& error) {
  if (split != 5 && split != 6) {
    error = "voxel split must be 5 or 6, got " + std::to_string(split);
    return false;
  }
  if (G.filled.size() != size_t(G.nx) * G.ny * G.nz || G.filledCount() == 0) {
    error = "voxel grid has no filled voxels";
    return false;
  }
  static const int five[5][4] = {
      {0, 4, 2, 1}, {2, 1, 7, 3}, {1, 4, 7, 5}, {2, 7, 4, 6}, {2, 4, 7, 1}};
  // Kuhn: walk 0 -> 7 adding one axis at a time; corner bits are (x=4, y=2, z=1). Orientation
  // positive for even permutations of (x,y,z); odd ones get two corners swapped.
  static const int six[6][4] = {{0, 4, 6, 7}, {0, 6, 2, 7}, {0, 2, 3, 7},
                                {0, 3, 1, 7}, {0, 1, 5, 7}, {0, 5, 4, 7}};
  const long long sy = G.nz + 1, sx = (G.ny + 1) * sy;
  std::unordered_map<long long, int> index;
  std::vector<Eigen::Vector3d> verts;
  std::vector<std::array<int, 4>> tets;
  for (int i = 0; i < G.nx; ++i)
    for (int j = 0; j < G.ny; ++j)
      for (int k = 0; k < G.nz; ++k) {
        if (!G.at(i, j, k)) continue;
        int corner[8];
        for (int c = 0; c < 8; ++c) {
          int ci = i + (c >> 2 & 1), cj = j + (c >> 1 & 1), ck = k + (c & 1);
          long long key = ci * sx + cj * sy + ck;
          auto it = index.find(key);
          if (it == index.end()) {
            it = index.emplace(key, int(verts.size())).first;
            verts.push_back(G.origin + G.dx * Eigen::Vector3d(ci, cj, ck));
          }
          corner[c] = it->second;
        }
        if (split == 5)
          for (auto& t : five)
            tets.push_back({corner[t[0]], corner[t[1]], corner[t[2]], corner[t[3]]});
        else
          for (auto& t : six)
            tets.push_back({corner[t[0]], corner[t[1]], corner[t[2]], corner[t[3]]});
      }
  M.V.resize(verts.size(), 3);
  for (size_t v = 0; v < verts.size(); ++v) M.V.row(v) = verts[v].transpose();
  M.T.resize(tets.size(), 4);
  for (size_t t = 0; t < tets.size(); ++t)
    for (int c = 0; c < 4; ++c) M.T(t, c) = tets[t][c];
  return true;
}

}  // namespace deform
