// Voxel grids -> tets: the 6-split is conforming, the homework's 5-split is not; volumes.
#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "deform/deform.h"
#include "test_util.h"

using namespace deform;

namespace {

// How many tets hold each triangle face.
std::map<std::array<int, 3>, int> faceUse(const Eigen::MatrixXi& T) {
  std::map<std::array<int, 3>, int> use;
  static const int face[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};
  for (int t = 0; t < T.rows(); ++t)
    for (auto& f : face) {
      std::array<int, 3> k = {T(t, f[0]), T(t, f[1]), T(t, f[2])};
      std::sort(k.begin(), k.end());
      ++use[k];
    }
  return use;
}

// Exposed voxel faces (a filled voxel next to an empty one or the grid's edge).
int exposedFaces(const VoxelGrid& G) {
  int n = 0;
  auto filled = [&](int i, int j, int k) {
    return i >= 0 && j >= 0 && k >= 0 && i < G.nx && j < G.ny && k < G.nz && G.at(i, j, k);
  };
  for (int i = 0; i < G.nx; ++i)
    for (int j = 0; j < G.ny; ++j)
      for (int k = 0; k < G.nz; ++k)
        if (G.at(i, j, k))
          n += !filled(i - 1, j, k) + !filled(i + 1, j, k) + !filled(i, j - 1, k) +
               !filled(i, j + 1, k) + !filled(i, j, k - 1) + !filled(i, j, k + 1);
  return n;
}

// A 3x3x2 grid with a two-voxel notch on top: neighbours in every direction.
VoxelGrid smallGrid() {
  VoxelGrid G;
  G.origin = Eigen::Vector3d(-1, 0.5, 2);
  G.dx = 0.25;
  G.nx = 3;
  G.ny = 3;
  G.nz = 2;
  G.filled.assign(18, 1);
  G.filled[(1 * 3 + 1) * 2 + 1] = 0;
  G.filled[(1 * 3 + 0) * 2 + 1] = 0;  // face-adjacent to the other hole: a manifold boundary
  return G;
}

void checkSplit6Conforming(const VoxelGrid& G) {
  TetMesh M;
  std::string err;
  ASSERT_TRUE(voxelsToTets(G, 6, M, err)) << err;
  ASSERT_EQ(M.T.rows(), 6 * G.filledCount());
  Eigen::VectorXd vol = tetVolumes(M);
  EXPECT_GT(vol.minCoeff(), 0);
  EXPECT_NEAR(vol.sum(), G.filledCount() * std::pow(G.dx, 3), 1e-9 * vol.sum());
  // Conforming: every face is shared by exactly two tets or is on the boundary, and the
  // boundary faces are exactly the exposed voxel faces (two triangles each).
  int boundary = 0;
  for (auto& e : faceUse(M.T)) {
    ASSERT_LE(e.second, 2);
    boundary += e.second == 1;
  }
  EXPECT_EQ(boundary, 2 * exposedFaces(G));
  TriSurface B = boundarySurface(M);
  EXPECT_TRUE(checkClosedManifold(B, err)) << err;
  EXPECT_NEAR(enclosedVolume(B), vol.sum(), 1e-9 * vol.sum());
  // Shared grid vertices are merged: one vertex per used grid corner.
  std::set<std::array<double, 3>> distinct;
  for (int v = 0; v < M.V.rows(); ++v) distinct.insert({M.V(v, 0), M.V(v, 1), M.V(v, 2)});
  EXPECT_EQ(distinct.size(), size_t(M.V.rows()));
}

}  // namespace

TEST(VoxelSplit, SixIsConforming) { checkSplit6Conforming(smallGrid()); }

TEST(VoxelSplit, SixIsConformingOnSpot) {
  HW3_FILE(p, "voxels/spot_voxel_info.txt");
  VoxelGrid G;
  std::string err;
  ASSERT_TRUE(readVoxelGrid(p, G, err)) << err;
  checkSplit6Conforming(G);
}

TEST(VoxelSplit, FiveIsNotConformingAcrossNeighbours) {
  VoxelGrid G = smallGrid();
  TetMesh M;
  std::string err;
  ASSERT_TRUE(voxelsToTets(G, 5, M, err)) << err;
  EXPECT_EQ(M.T.rows(), 5 * G.filledCount());
  Eigen::VectorXd vol = tetVolumes(M);
  EXPECT_GT(vol.minCoeff(), 0);
  EXPECT_NEAR(vol.sum(), G.filledCount() * std::pow(G.dx, 3), 1e-12);
  // Neighbouring voxels split their shared face along different diagonals, so faces that
  // should be interior appear once: more single-use faces than the exposed surface has.
  int boundary = 0;
  for (auto& e : faceUse(M.T)) boundary += e.second == 1;
  EXPECT_GT(boundary, 2 * exposedFaces(G));
  EXPECT_FALSE(checkClosedManifold(boundarySurface(M), err));
  // A single voxel has no neighbour to disagree with.
  VoxelGrid one;
  one.nx = one.ny = one.nz = 1;
  one.filled = {1};
  ASSERT_TRUE(voxelsToTets(one, 5, M, err));
  EXPECT_TRUE(checkClosedManifold(boundarySurface(M), err)) << err;
}

TEST(VoxelSplit, FiveNumbersVerticesByFirstUse) {
  VoxelGrid G = smallGrid();
  TetMesh M;
  std::string err;
  ASSERT_TRUE(voxelsToTets(G, 5, M, err)) << err;
  // Visiting filled voxels in (i, j, k) order and corners 0..7 in each, vertex numbers appear
  // in increasing order of first use.
  int next = 0;
  for (int i = 0, t = 0; i < G.nx; ++i)
    for (int j = 0; j < G.ny; ++j)
      for (int k = 0; k < G.nz; ++k) {
        if (!G.at(i, j, k)) continue;
        for (int c = 0; c < 8; ++c) {
          Eigen::RowVector3d p =
              (G.origin + G.dx * Eigen::Vector3d(i + (c >> 2 & 1), j + (c >> 1 & 1), k + (c & 1)))
                  .transpose();
          int v = -1;
          for (int r = 0; r < M.V.rows(); ++r)
            if ((M.V.row(r) - p).norm() < 1e-12) v = r;
          ASSERT_GE(v, 0);
          if (v >= next) {
            EXPECT_EQ(v, next);
            next = v + 1;
          }
        }
        t += 5;
      }
  EXPECT_EQ(next, M.V.rows());
}

TEST(VoxelSplit, RejectsBadInput) {
  VoxelGrid G = smallGrid();
  TetMesh M;
  std::string err;
  EXPECT_FALSE(voxelsToTets(G, 4, M, err));
  EXPECT_NE(err.find("5 or 6"), std::string::npos);
  std::fill(G.filled.begin(), G.filled.end(), 0);
  EXPECT_FALSE(voxelsToTets(G, 6, M, err));
  EXPECT_NE(err.find("no filled"), std::string::npos);
}
