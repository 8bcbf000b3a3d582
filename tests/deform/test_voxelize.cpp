// Voxelization of closed surfaces and the padded voxel_info.txt round trip.
#include <cmath>
#include <fstream>
#include <sstream>

#include "deform/deform.h"
#include "test_util.h"

using namespace deform;

TEST(Voxelize, CubeIsExact) {
  // Centres sit at multiples of dx (origin = min - dx), never on the cube's faces.
  TriSurface S = makeBox(Eigen::Vector3d(0.05, 0.05, 0.05), Eigen::Vector3d(1.05, 0.65, 0.45));
  VoxelGrid G;
  std::string err;
  ASSERT_TRUE(voxelizeSurface(S, 0.1, G, err)) << err;
  EXPECT_EQ(G.filledCount(), 10 * 6 * 4);
  // Padded by one voxel: the outer layer is empty.
  for (int i = 0; i < G.nx; ++i)
    for (int j = 0; j < G.ny; ++j)
      for (int k = 0; k < G.nz; ++k) {
        if (i == 0 || j == 0 || k == 0 || i == G.nx - 1 || j == G.ny - 1 || k == G.nz - 1) {
          EXPECT_FALSE(G.at(i, j, k));
        }
      }
  TetMesh M;
  ASSERT_TRUE(voxelsToTets(G, 6, M, err)) << err;
  EXPECT_NEAR(tetVolumes(M).sum(), enclosedVolume(S), 1e-12);
}

TEST(Voxelize, SphereVolumeIsClose) {
  TriSurface S = makeSphere(3, 1.0);
  std::string err;
  ASSERT_TRUE(checkClosedManifold(S, err)) << err;
  VoxelGrid G;
  ASSERT_TRUE(voxelizeSurface(S, 0.05, G, err)) << err;
  double filled = G.filledCount() * std::pow(G.dx, 3);
  EXPECT_NEAR(filled, enclosedVolume(S), 0.02 * enclosedVolume(S));
}

TEST(Voxelize, RoundTripInHomeworkFormat) {
  TriSurface S = makeSphere(2, 0.7);
  VoxelGrid G, R;
  std::string err, d = scratchDir();
  ASSERT_TRUE(voxelizeSurface(S, 0.1, G, err)) << err;
  const std::string p = d + "/sphere_voxel_info.txt";
  ASSERT_TRUE(writeVoxelGrid(p, G, err)) << err;
  ASSERT_TRUE(readVoxelGrid(p, R, err)) << err;
  EXPECT_EQ(R.nx, G.nx);
  EXPECT_EQ(R.ny, G.ny);
  EXPECT_EQ(R.nz, G.nz);
  EXPECT_EQ(R.origin, G.origin);
  EXPECT_EQ(R.dx, G.dx);
  EXPECT_EQ(R.filled, G.filled);
  // The homework's layout: a header line, then (nx+1)(ny+1) tokens of nz+1 characters, the
  // padding (last character, j = ny, i = nx) all zero.
  std::ifstream in(p);
  std::string header, tok;
  std::getline(in, header);
  std::istringstream hs(header);
  double x;
  int n = 0;
  while (hs >> x) ++n;
  EXPECT_EQ(n, 7);
  std::vector<std::string> toks;
  while (in >> tok) toks.push_back(tok);
  ASSERT_EQ(toks.size(), size_t(G.nx + 1) * (G.ny + 1));
  for (int i = 0; i <= G.nx; ++i)
    for (int j = 0; j <= G.ny; ++j) {
      const std::string& t = toks[size_t(i) * (G.ny + 1) + j];
      ASSERT_EQ(t.size(), size_t(G.nz + 1));
      EXPECT_EQ(t.back(), '0');
      for (int k = 0; k < G.nz; ++k)
        EXPECT_EQ(t[k], (i < G.nx && j < G.ny && G.at(i, j, k)) ? '1' : '0');
    }
}

TEST(Voxelize, RejectsBadInput) {
  VoxelGrid G;
  std::string err;
  EXPECT_FALSE(voxelizeSurface(makeSphere(1, 1), 0, G, err));
  EXPECT_FALSE(voxelizeSurface(makeSphere(1, 1), 1e-5, G, err));  // grid far too large
  EXPECT_NE(err.find("too large"), std::string::npos) << err;
  EXPECT_FALSE(voxelizeSurface(makeBox({0, 0, 0}, {0.1, 0.1, 0.1}), 10, G, err));
  EXPECT_NE(err.find("no voxel"), std::string::npos) << err;
}

TEST(VoxelFile, RejectsBrokenFiles) {
  std::string d = scratchDir(), err;
  VoxelGrid G;
  writeText(d + "/empty.txt", "");
  EXPECT_FALSE(readVoxelGrid(d + "/empty.txt", G, err));
  EXPECT_NE(err.find("empty"), std::string::npos) << err;
  writeText(d + "/zeros.txt", "0 0 0 1 1 1 1\n00\n00\n00\n00\n");
  EXPECT_FALSE(readVoxelGrid(d + "/zeros.txt", G, err));
  EXPECT_NE(err.find("no filled"), std::string::npos) << err;
  writeText(d + "/short.txt", "0 0 0 1 2 2 2\n110\n110\n");
  EXPECT_FALSE(readVoxelGrid(d + "/short.txt", G, err));
  EXPECT_NE(err.find("truncated"), std::string::npos) << err;
  writeText(d + "/bad.txt", "0 0 0 1 1 1 1\n1x\n");
  EXPECT_FALSE(readVoxelGrid(d + "/bad.txt", G, err));
  EXPECT_NE(err.find("bad.txt:2:"), std::string::npos) << err;
  writeText(d + "/dx.txt", "0 0 0 -1 1 1 1\n1\n");
  EXPECT_FALSE(readVoxelGrid(d + "/dx.txt", G, err));
  writeText(d + "/header.txt", "0 0 zero 1 1 1 1\n1\n");
  EXPECT_FALSE(readVoxelGrid(d + "/header.txt", G, err));
  EXPECT_NE(err.find("header.txt:1:"), std::string::npos) << err;
  EXPECT_FALSE(readVoxelGrid(d + "/missing.txt", G, err));
  EXPECT_NE(err.find("cannot open"), std::string::npos) << err;
}
