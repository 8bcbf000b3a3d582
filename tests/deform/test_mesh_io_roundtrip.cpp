// Every tet mesh and surface reader/writer round trip, and broken-file handling.
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstring>

#include "deform/deform.h"
#include "test_util.h"

using namespace deform;

namespace {

TetMesh sampleTetMesh() {
  // A TetGen mesh of a sphere: irrational coordinates exercise full-precision output.
  TriSurface S = makeSphere(1, 1.3);
  TetMesh M;
  HandleVertices hv;
  int n;
  std::vector<std::string> notes;
  std::string err;
  EXPECT_TRUE(tetrahedralizeSurface(S, HandleGeometry(), TetgenOptions(), M, hv, n, notes, err))
      << err;
  return M;
}

std::string binaryStl(const std::vector<std::array<float, 9>>& tris, uint32_t count) {
  std::string s(80, ' ');
  s.append(reinterpret_cast<const char*>(&count), 4);
  for (auto& t : tris) {
    float normal[3] = {0, 0, 0};
    s.append(reinterpret_cast<const char*>(normal), 12);
    s.append(reinterpret_cast<const char*>(t.data()), 36);
    s.append(2, '\0');
  }
  return s;
}

}  // namespace

TEST(MeshIo, TetMeshRoundTrips) {
  TetMesh M = sampleTetMesh();
  ASSERT_GT(M.T.rows(), 10);
  std::string d = scratchDir(), err;
  for (const char* name : {"/m.mesh", "/m.node", "/m.vtk"}) {
    ASSERT_TRUE(writeTetMesh(d + name, M, err)) << err;
    TetMesh R;
    ASSERT_TRUE(readTetMesh(d + name, R, err)) << name << ": " << err;
    EXPECT_EQ(R.V, M.V) << name;  // 17 significant digits: exact
    EXPECT_EQ(R.T, M.T) << name;
  }
  TetMesh R;
  ASSERT_TRUE(readTetMesh(d + "/m.ele", R, err)) << err;  // the .ele name finds the .node
  EXPECT_EQ(R.T, M.T);
  ASSERT_TRUE(writeTetMeshText(d + "/v.txt", d + "/t.txt", M, err)) << err;
  ASSERT_TRUE(readTetMeshText(d + "/v.txt", d + "/t.txt", R, err)) << err;
  EXPECT_EQ(R.V, M.V);
  EXPECT_EQ(R.T, M.T);
  // No temporaries left behind.
  EXPECT_FALSE(fileExists(d + "/m.mesh.tmp." + std::to_string(::getpid())));
}

TEST(MeshIo, BoundarySurfaceRoundTrips) {
  TetMesh M = sampleTetMesh();
  TriSurface B = boundarySurface(M);
  std::string d = scratchDir(), err;
  ASSERT_TRUE(checkClosedManifold(B, err)) << err;
  EXPECT_GT(enclosedVolume(B), 0);  // outward
  EXPECT_NEAR(enclosedVolume(B), tetVolumes(M).sum(), 1e-12);
  for (const char* name : {"/b.stl", "/b.off", "/b.obj"}) {
    ASSERT_TRUE(writeTetMesh(d + name, M, err)) << err;
    TriSurface R;
    ASSERT_TRUE(readSurface(d + name, R, err)) << name << ": " << err;
    R = cleanSurface(R);
    EXPECT_EQ(R.F.rows(), B.F.rows()) << name;
    EXPECT_EQ(R.V.rows(), B.V.rows()) << name;
    EXPECT_TRUE(checkClosedManifold(R, err)) << name << ": " << err;
    EXPECT_NEAR(enclosedVolume(R), enclosedVolume(B), 1e-12) << name;
  }
}

TEST(MeshIo, ReadsBinaryStl) {
  std::string d = scratchDir(), err;
  TriSurface box = makeBox({0, 0, 0}, {1, 2, 3});
  std::vector<std::array<float, 9>> tris;
  for (int f = 0; f < box.F.rows(); ++f) {
    std::array<float, 9> t;
    for (int c = 0; c < 3; ++c)
      for (int x = 0; x < 3; ++x) t[3 * c + x] = float(box.V(box.F(f, c), x));
    tris.push_back(t);
  }
  // A binary file whose header starts with "solid" must still be read as binary.
  std::string data = binaryStl(tris, 12);
  data.replace(0, 5, "solid");
  writeText(d + "/box.stl", data);
  TriSurface S;
  ASSERT_TRUE(readSurface(d + "/box.stl", S, err)) << err;
  EXPECT_EQ(S.F.rows(), 12);
  S = cleanSurface(S);
  EXPECT_EQ(S.V.rows(), 8);
  EXPECT_TRUE(checkClosedManifold(S, err)) << err;
  EXPECT_NEAR(enclosedVolume(S), 6.0, 1e-12);
}

TEST(MeshIo, ReadsHomeworkStls) {
  HW3_FILE(bunny, "BBW/bunny.stl");  // binary
  HW3_FILE(frame, "BBW/frame.stl");  // ASCII
  TriSurface S;
  std::string err;
  ASSERT_TRUE(readSurface(bunny, S, err)) << err;
  EXPECT_EQ(S.F.rows(), 13828);
  EXPECT_TRUE(checkClosedManifold(cleanSurface(S), err)) << err;
  ASSERT_TRUE(readSurface(frame, S, err)) << err;
  EXPECT_EQ(S.F.rows(), 96);
  EXPECT_EQ(cleanSurface(S).V.rows(), 40);
}

TEST(MeshIo, RejectsBrokenStl) {
  std::string d = scratchDir(), err;
  TriSurface S;
  const std::string facet =
      "facet normal 0 0 1\n outer loop\n  vertex 0 0 0\n  vertex 1 0 0\n  vertex 0 1 0\n "
      "endloop\nendfacet\n";
  writeText(d + "/ok.stl", "solid t\n" + facet + "endsolid t\n");
  ASSERT_TRUE(readSurface(d + "/ok.stl", S, err)) << err;
  writeText(d + "/trunc.stl", "solid t\n" + facet + facet.substr(0, 40));
  EXPECT_FALSE(readSurface(d + "/trunc.stl", S, err));
  EXPECT_NE(err.find("trunc.stl:"), std::string::npos) << err;
  std::string nanFacet = facet;
  nanFacet.replace(nanFacet.find("vertex 1 0 0"), 12, "vertex nan 0 0");
  writeText(d + "/nan.stl", "solid t\n" + nanFacet + "endsolid t\n");
  EXPECT_FALSE(readSurface(d + "/nan.stl", S, err));
  EXPECT_NE(err.find("nan.stl:5:"), std::string::npos) << err;
  writeText(d + "/zero.stl", "solid t\nendsolid t\n");
  EXPECT_FALSE(readSurface(d + "/zero.stl", S, err));
  EXPECT_NE(err.find("no triangles"), std::string::npos) << err;
  writeText(d + "/empty.stl", "");
  EXPECT_FALSE(readSurface(d + "/empty.stl", S, err));
  // Binary: zero faces, truncated, NaN.
  writeText(d + "/zero_bin.stl", binaryStl({}, 0));
  EXPECT_FALSE(readSurface(d + "/zero_bin.stl", S, err));
  EXPECT_NE(err.find("no triangles"), std::string::npos) << err;
  std::array<float, 9> t = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  std::string bin = binaryStl({t, t}, 2);
  writeText(d + "/trunc_bin.stl", bin.substr(0, bin.size() - 20));
  EXPECT_FALSE(readSurface(d + "/trunc_bin.stl", S, err));
  EXPECT_NE(err.find("truncated"), std::string::npos) << err;
  t[4] = std::nanf("");
  writeText(d + "/nan_bin.stl", binaryStl({t}, 1));
  EXPECT_FALSE(readSurface(d + "/nan_bin.stl", S, err));
  EXPECT_NE(err.find("non-finite"), std::string::npos) << err;
  writeText(d + "/short_bin.stl", std::string(30, 'x'));
  EXPECT_FALSE(readSurface(d + "/short_bin.stl", S, err));
  EXPECT_FALSE(readSurface(d + "/missing.stl", S, err));
  EXPECT_NE(err.find("cannot open"), std::string::npos) << err;
}

TEST(MeshIo, RejectsBrokenOffObjAndTetFiles) {
  std::string d = scratchDir(), err;
  TriSurface S;
  TetMesh M;
  writeText(d + "/a.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 5\n");
  EXPECT_FALSE(readSurface(d + "/a.off", S, err));
  EXPECT_NE(err.find("a.off:6:"), std::string::npos) << err;
  writeText(d + "/b.off", "OFF\n4 1 0\n0 0 0\n1 0 0\n");
  EXPECT_FALSE(readSurface(d + "/b.off", S, err));
  writeText(d + "/c.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n");
  EXPECT_FALSE(readSurface(d + "/c.obj", S, err));
  EXPECT_NE(err.find("c.obj:4:"), std::string::npos) << err;
  writeText(d + "/d.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1/1 2/2 3/3 4/4\nf -1 -2 -3\n");
  ASSERT_TRUE(readSurface(d + "/d.obj", S, err)) << err;
  EXPECT_EQ(S.F.rows(), 3);  // quad fan-triangulated, negative indices
  writeText(d + "/e.mesh", "MeshVersionFormatted 1\nDimension 3\nVertices\n4\n0 0 0 0\n");
  EXPECT_FALSE(readTetMesh(d + "/e.mesh", M, err));
  EXPECT_NE(err.find("truncated"), std::string::npos) << err;
  writeText(d + "/f.mesh",
            "MeshVersionFormatted 1\nDimension 3\nVertices\n4\n0 0 0 0\n1 0 0 0\n0 1 0 0\n0 0 1 "
            "0\nTetrahedra\n1\n1 2 3 5 0\nEnd\n");
  EXPECT_FALSE(readTetMesh(d + "/f.mesh", M, err));
  EXPECT_NE(err.find("vertex 4"), std::string::npos) << err;
  writeText(d + "/g.node", "4 3 0 0\n0 0 0 0\n1 1 0 0\n2 0 1 0\n3 0 0 1\n");
  EXPECT_FALSE(readTetMesh(d + "/g.node", M, err));  // no .ele
  EXPECT_NE(err.find("g.ele"), std::string::npos) << err;
  writeText(d + "/h.vtk", "# vtk DataFile Version 3.0\nx\nBINARY\n");
  EXPECT_FALSE(readTetMesh(d + "/h.vtk", M, err));
  EXPECT_FALSE(readTetMesh(d + "/i.xyz", M, err));
  EXPECT_NE(err.find("unknown"), std::string::npos) << err;
}

TEST(MeshIo, WriterFailsCleanly) {
  TetMesh M = sampleTetMesh();
  std::string err;
  EXPECT_FALSE(writeTetMesh("/nonexistent_dir_scadform/m.mesh", M, err));
  EXPECT_NE(err.find("cannot write"), std::string::npos) << err;
  std::string d = scratchDir();
  EXPECT_FALSE(writeTetMesh(d + "/m.xyz", M, err));
  EXPECT_FALSE(fileExists(d + "/m.xyz"));
}
