// Readers the BBW reference tests depend on: the vertex/tet text pair and voxel files (5-split).
#include <cmath>

#include "deform/deform.h"
#include "test_util.h"

using namespace deform;

TEST(TetMeshText, ReadsFrameReferenceMesh) {
  HW3_FILE(v, "BBW/results/frame_tetmesh_v.txt");
  HW3_FILE(t, "BBW/results/frame_tetmesh_t.txt");
  TetMesh M;
  std::string err;
  ASSERT_TRUE(readTetMeshText(v, t, M, err)) << err;
  EXPECT_EQ(M.V.rows(), 148);
  EXPECT_EQ(M.T.rows(), 342);
  EXPECT_EQ(M.V.row(0), Eigen::RowVector3d(-13, -13, 0));
  EXPECT_GE(M.T.minCoeff(), 0);
  EXPECT_LT(M.T.maxCoeff(), 148);
  // The frame is a closed solid: its boundary is closed and encloses the tets' volume.
  TriSurface B = boundarySurface(M);
  EXPECT_TRUE(checkClosedManifold(B, err)) << err;
  EXPECT_NEAR(std::abs(tetVolumes(M).sum()), std::abs(enclosedVolume(B)), 1e-9);
}

TEST(TetMeshText, RejectsBadRowsAndIndices) {
  std::string d = scratchDir(), err;
  writeText(d + "/v.txt", "0 0 0\n1 0 0\n0 1 0\n0 0 1\n");
  writeText(d + "/t.txt", "0 1 2 3\n");
  TetMesh M;
  ASSERT_TRUE(readTetMeshText(d + "/v.txt", d + "/t.txt", M, err)) << err;
  EXPECT_NEAR(tetVolumes(M)(0), 1.0 / 6, 1e-15);
  writeText(d + "/t2.txt", "0 1 2 4\n");
  EXPECT_FALSE(readTetMeshText(d + "/v.txt", d + "/t2.txt", M, err));
  EXPECT_NE(err.find("vertex 4"), std::string::npos) << err;
  writeText(d + "/v2.txt", "0 0 0\n1 0\n");
  EXPECT_FALSE(readTetMeshText(d + "/v2.txt", d + "/t.txt", M, err));
  EXPECT_NE(err.find("v2.txt:2:"), std::string::npos) << err;
  writeText(d + "/v3.txt", "0 0 0\n1 nan 0\n");
  EXPECT_FALSE(readTetMeshText(d + "/v3.txt", d + "/t.txt", M, err));
  EXPECT_NE(err.find("v3.txt:2:"), std::string::npos) << err;
  EXPECT_FALSE(readTetMeshText(d + "/missing.txt", d + "/t.txt", M, err));
  EXPECT_NE(err.find("cannot open"), std::string::npos) << err;
}

TEST(VoxelFile, ReadsHandWrittenCube) {
  HW3_FILE(p, "BBW/cube_voxel_info.txt");
  VoxelGrid G;
  std::string err;
  ASSERT_TRUE(readVoxelGrid(p, G, err)) << err;
  EXPECT_EQ(G.nx, 1);
  EXPECT_EQ(G.ny, 1);
  EXPECT_EQ(G.nz, 1);
  EXPECT_EQ(G.filledCount(), 1);
  TetMesh M;
  ASSERT_TRUE(voxelsToTets(G, 5, M, err)) << err;
  ASSERT_EQ(M.V.rows(), 8);
  ASSERT_EQ(M.T.rows(), 5);
  // The homework's corner order: c -> (c>>2&1, c>>1&1, c&1).
  for (int c = 0; c < 8; ++c)
    EXPECT_EQ(M.V.row(c), Eigen::RowVector3d(c >> 2 & 1, c >> 1 & 1, c & 1)) << c;
  Eigen::MatrixXi expected(5, 4);
  expected << 0, 4, 2, 1, 2, 1, 7, 3, 1, 4, 7, 5, 2, 7, 4, 6, 2, 4, 7, 1;
  EXPECT_EQ(M.T, expected);
  Eigen::VectorXd vol = tetVolumes(M);
  EXPECT_GT(vol.minCoeff(), 0);
  EXPECT_NEAR(vol.sum(), 1.0, 1e-15);
}

TEST(VoxelFile, ReadsPaddedAssignmentFiles) {
  HW3_FILE(spot, "voxels/spot_voxel_info.txt");
  HW3_FILE(bunny, "voxels/bunny_voxel_info.txt");
  for (const std::string& p : {spot, bunny}) {
    VoxelGrid G;
    std::string err;
    ASSERT_TRUE(readVoxelGrid(p, G, err)) << err;
    EXPECT_GT(G.filledCount(), 1000) << p;
    for (int split : {5, 6}) {
      TetMesh M;
      ASSERT_TRUE(voxelsToTets(G, split, M, err)) << err;
      EXPECT_EQ(M.T.rows(), split * G.filledCount());
      Eigen::VectorXd vol = tetVolumes(M);
      EXPECT_GT(vol.minCoeff(), 0);
      EXPECT_NEAR(vol.sum(), G.filledCount() * std::pow(G.dx, 3),
                  1e-9 * G.filledCount() * std::pow(G.dx, 3));
    }
  }
  VoxelGrid G;
  std::string err;
  ASSERT_TRUE(readVoxelGrid(spot, G, err));
  EXPECT_EQ(G.nx, 46);
  EXPECT_EQ(G.ny, 81);
  EXPECT_EQ(G.nz, 83);
  EXPECT_DOUBLE_EQ(G.dx, 0.125);
}
