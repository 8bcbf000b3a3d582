// projection(cut=false|true) of meshes and surface() of .dat files against openscad 2021.01.
#include "oracle.h"

using namespace csg;
using namespace csg2d_test;

namespace {

// A closed tilted wedge (triangular prism) as a polygon mesh, and the same as a polyhedron.
const std::vector<Vec3> kPts = {{0, 0, -1}, {6, 0, -1}, {0, 4, 2}, {1, 1, 3}, {7, 1, 3}, {1, 5, 6}};
const char* kPolyhedron =
    "polyhedron(points=[[0,0,-1],[6,0,-1],[0,4,2],[1,1,3],[7,1,3],[1,5,6]],"
    "faces=[[0,1,2],[5,4,3],[0,3,4,1],[1,4,5,2],[2,5,3,0]])";

PolyMesh wedge() {
  // openscad's polyhedron faces are clockwise from outside; ours are counter-clockwise.
  const std::vector<std::vector<int>> faces = {
      {0, 1, 2}, {5, 4, 3}, {0, 3, 4, 1}, {1, 4, 5, 2}, {2, 5, 3, 0}};
  PolyMesh m;
  for (const auto& f : faces) {
    std::vector<Vec3> face;
    for (auto it = f.rbegin(); it != f.rend(); ++it) face.push_back(kPts[*it]);
    m.faces.push_back(face);
  }
  return m;
}

PolyMesh cube(double z0) {
  PolyMesh m;
  const double z1 = z0 + 1;
  auto P = [&](int x, int y, int top) -> Vec3 { return {double(x), double(y), top ? z1 : z0}; };
  m.faces = {{P(0, 0, 0), P(0, 1, 0), P(1, 1, 0), P(1, 0, 0)},
             {P(0, 0, 1), P(1, 0, 1), P(1, 1, 1), P(0, 1, 1)},
             {P(0, 0, 0), P(1, 0, 0), P(1, 0, 1), P(0, 0, 1)},
             {P(1, 0, 0), P(1, 1, 0), P(1, 1, 1), P(1, 0, 1)},
             {P(1, 1, 0), P(0, 1, 0), P(0, 1, 1), P(1, 1, 1)},
             {P(0, 1, 0), P(0, 0, 0), P(0, 0, 1), P(0, 1, 1)}};
  return m;
}

}  // namespace

TEST(Projection, ShadowOfATiltedWedge) {
  REQUIRE_OPENSCAD();
  const Polygon2 p = projectMesh(wedge(), false);
  EXPECT_GT(polygonArea(p), 0);
  expectSameSolid(std::string("linear_extrude(1) projection() ") + kPolyhedron + ";", prism(p));
}

TEST(Projection, CutThroughAndOnFaces) {
  REQUIRE_OPENSCAD();
  expectSameSolid(std::string("linear_extrude(1) projection(cut=true) ") + kPolyhedron + ";",
                  prism(projectMesh(wedge(), true)));
  // openscad keeps a face lying in z=0, from above or below.
  for (double z0 : {0.0, -1.0, -0.5}) {
    const Polygon2 c = projectMesh(cube(z0), true);
    EXPECT_NEAR(polygonArea(c), 1.0, 1e-9) << z0;
  }
  EXPECT_TRUE(projectMesh(cube(0.5), true).outlines.empty());
}

TEST(Surface, DatFileMatchesOpenscad) {
  REQUIRE_OPENSCAD();
  const std::string dir = tempDir();
  {
    std::ofstream f(dir + "/hm.dat");
    f << "# a height map\n1 2 3 2\n4 5 6 1.5\n\n0 1 0 0.25\n";
  }
  {
    std::ofstream f(dir + "/ragged.dat");
    f << "1 2 3\n4 5\n";
  }
  for (bool center : {false, true}) {
    PolyMesh m;
    std::string err;
    ASSERT_TRUE(surfaceFromFile(dir + "/hm.dat", center, false, &m, &err)) << err;
    expectSameSolid(
        "surface(file=\"" + dir + "/hm.dat\", center=" + (center ? "true" : "false") + ");", m);
  }
  PolyMesh r;
  std::string err;
  ASSERT_TRUE(surfaceFromFile(dir + "/ragged.dat", true, true, &r, &err)) << err;
  expectSameSolid("surface(file=\"" + dir + "/ragged.dat\", center=true, invert=true);", r);
  EXPECT_FALSE(surfaceFromFile(dir + "/missing.dat", false, false, &r, &err));
  EXPECT_EQ(err, "The file '" + dir + "/missing.dat' couldn't be opened.");
}
