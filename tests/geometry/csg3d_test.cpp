// Unit tests of csg/'s 3D half on hand-built node trees (no interpreter needed), plus the
// ASCII STL writer against openscad's own output when openscad is installed.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <set>
#include <sstream>

#include "csg/csg.h"
#include "geometry.h"

namespace {

using scad::Node;
using scad::NodePtr;
using scad::Param;

Param vec(std::initializer_list<double> xs) {
  std::vector<Param> l;
  for (double x : xs) l.push_back(Param::makeNumber(x));
  return Param::makeList(l);
}

NodePtr node(const std::string& name, std::vector<std::pair<std::string, Param>> params = {},
             std::vector<NodePtr> kids = {}) {
  auto n = std::make_shared<Node>();
  n->name = name;
  n->params = std::move(params);
  n->children = std::move(kids);
  return n;
}

NodePtr cube(double x, double y, double z, bool center = false) {
  return node("cube", {{"size", vec({x, y, z})}, {"center", Param::makeBool(center)}});
}

NodePtr sphere(double r, double fn) {
  return node("sphere", {{"$fn", Param::makeNumber(fn)},
                         {"$fa", Param::makeNumber(12)},
                         {"$fs", Param::makeNumber(2)},
                         {"r", Param::makeNumber(r)}});
}

NodePtr translate(double x, double y, double z, NodePtr child) {
  std::vector<Param> rows = {vec({1, 0, 0, x}), vec({0, 1, 0, y}), vec({0, 0, 1, z}),
                             vec({0, 0, 0, 1})};
  return node("multmatrix", {{"", Param::makeList(rows)}}, {std::move(child)});
}

csg::RenderResult renderTree(const NodePtr& root, std::vector<std::string>* lines = nullptr) {
  return csg::render(*root, [&](const std::string& l) {
    if (lines) lines->push_back(l);
  });
}

TEST(Fragments, FollowsOpenscadRule) {
  EXPECT_EQ(csg::fragmentsFromR(1, 0, 2, 12), 5);      // r*2pi/$fs = 3.14 -> minimum 5
  EXPECT_EQ(csg::fragmentsFromR(10, 0, 2, 12), 30);    // 360/$fa wins
  EXPECT_EQ(csg::fragmentsFromR(10, 0, 1, 1), 63);     // ceil(62.83)
  EXPECT_EQ(csg::fragmentsFromR(1, 2, 2, 12), 3);      // $fn < 3 -> 3
  EXPECT_EQ(csg::fragmentsFromR(1, 7.9, 2, 12), 7);    // $fn truncates
  EXPECT_EQ(csg::fragmentsFromR(1e-7, 50, 2, 12), 3);  // below the grid: 3
  EXPECT_EQ(csg::fragmentsFromR(1, 0, 0, 12), 30);     // $fs clamped to 0.01
  EXPECT_EQ(csg::fragmentsFromR(1e9, 0, 0, 0), csg::kMaxFragments);  // capped
  EXPECT_EQ(csg::fragmentsFromR(1, 1e9, 2, 12), csg::kMaxFragments);
}

TEST(DegreeTrig, ExactAtSpecialAngles) {
  EXPECT_EQ(csg::sinDeg(30), 0.5);
  EXPECT_EQ(csg::sinDeg(180), 0.0);
  EXPECT_EQ(csg::sinDeg(-90), -1.0);
  EXPECT_EQ(csg::sinDeg(390), 0.5);
  EXPECT_EQ(csg::cosDeg(60), 0.5);
  EXPECT_EQ(csg::cosDeg(90), 0.0);
  EXPECT_EQ(csg::cosDeg(120), -0.5);
  EXPECT_EQ(csg::cosDeg(180), -1.0);
  EXPECT_EQ(csg::sinDeg(45), csg::cosDeg(45));
  EXPECT_NEAR(csg::sinDeg(10), std::sin(10 * M_PI / 180), 1e-15);
}

TEST(Render, CubeVolumeAndBounds) {
  auto r = renderTree(cube(1, 2, 3, true));
  ASSERT_EQ(r.dimension, 3);
  EXPECT_EQ(r.mesh.vertices.size(), 8u);
  EXPECT_EQ(r.mesh.triangles.size(), 12u);
  EXPECT_NEAR(csg::meshVolume(r.mesh), 6, 1e-12);
  EXPECT_NEAR(csg::meshArea(r.mesh), 22, 1e-12);
  auto b = csg::meshBounds(r.mesh);
  EXPECT_EQ(b[0], -0.5);
  EXPECT_EQ(b[5], 1.5);
}

TEST(Render, DifferenceIsExact) {
  auto root = node("difference", {}, {cube(2, 2, 2), translate(1, 1, 1, cube(2, 2, 2))});
  auto r = renderTree(root);
  ASSERT_EQ(r.status, 0);
  ASSERT_EQ(r.dimension, 3);
  EXPECT_NEAR(csg::meshVolume(r.mesh), 7, 1e-9);
  EXPECT_NEAR(csg::meshArea(r.mesh), 24, 1e-9);
}

TEST(Render, CavityKeepsBothShellsOriented) {
  auto root = node("difference", {}, {cube(4, 4, 4, true), cube(2, 2, 2, true)});
  auto r = renderTree(root);
  ASSERT_EQ(r.dimension, 3);
  EXPECT_NEAR(csg::meshVolume(r.mesh), 56, 1e-9);
  EXPECT_NEAR(csg::meshArea(r.mesh), 96 + 24, 1e-9);
}

TEST(Render, DisjointUnionIsConcatenated) {
  auto root = node("union", {}, {cube(1, 1, 1), translate(3, 0, 0, cube(1, 1, 1))});
  auto r = renderTree(root);
  ASSERT_EQ(r.dimension, 3);
  EXPECT_EQ(r.mesh.vertices.size(), 16u);
  EXPECT_NEAR(csg::meshVolume(r.mesh), 2, 1e-12);
}

TEST(Render, IntersectionOfDisjointIsEmpty) {
  auto root = node("intersection", {}, {cube(1, 1, 1), translate(3, 0, 0, cube(1, 1, 1))});
  EXPECT_EQ(renderTree(root).dimension, 0);
}

TEST(Render, HullOfTwoSpheresIsConvexAndContainsThem) {
  auto root = node("hull", {}, {sphere(1, 16), translate(4, 0, 0, sphere(1, 16))});
  auto r = renderTree(root);
  ASSERT_EQ(r.dimension, 3);
  double v = csg::meshVolume(r.mesh);
  // Between the exact capsule's inscribed polytope and the exact capsule (4/3 pi + 4 pi).
  EXPECT_GT(v, 2 * csg::meshVolume(renderTree(sphere(1, 16)).mesh));
  EXPECT_LT(v, 4.0 / 3 * M_PI + 4 * M_PI);
}

TEST(Render, MinkowskiOfCubes) {
  auto root = node("minkowski", {}, {cube(1, 2, 3), cube(1, 1, 1, true)});
  auto r = renderTree(root);
  ASSERT_EQ(r.dimension, 3);
  EXPECT_NEAR(csg::meshVolume(r.mesh), 2 * 3 * 4, 1e-9);
}

TEST(Render, NonConvexMinkowskiUsesDecomposition) {
  // An L of two unit-overlapping boxes summed with a cube of side 0.5.
  auto L = node("union", {}, {cube(3, 1, 1), cube(1, 3, 1)});
  auto root = node("minkowski", {}, {L, cube(0.5, 0.5, 0.5)});
  auto r = renderTree(root);
  ASSERT_EQ(r.dimension, 3);
  // (3.5 x 1.5 + 1.5 x 2) x 1.5: the L grown by 0.5 in +x,+y,+z.
  EXPECT_NEAR(csg::meshVolume(r.mesh), (3.5 * 1.5 + 1.5 * 2.0) * 1.5, 1e-9);
}

TEST(Render, MixingWarnsWithOpenscadText) {
  auto sq = node("square", {{"size", vec({1, 1})}, {"center", Param::makeBool(false)}});
  auto root = node("union", {}, {cube(1, 1, 1), sq});
  std::vector<std::string> lines;
  auto r = renderTree(root, &lines);
  EXPECT_EQ(r.dimension, 3);
  ASSERT_GE(lines.size(), 2u);
  EXPECT_EQ(lines[0], "WARNING: Mixing 2D and 3D objects is not supported");
  EXPECT_EQ(lines[1], "WARNING: Ignoring 2D child object for 3D operation");
}

TEST(Render, HugeFnSphereIsRefused) {
  std::vector<std::string> lines;
  auto r = renderTree(sphere(1, 1e9), &lines);
  EXPECT_EQ(r.status, 1);
  ASSERT_FALSE(lines.empty());
  EXPECT_NE(lines.back().find("ERROR: sphere() would need"), std::string::npos);
}

TEST(Export, WriteIsAtomicAndFormatsAreReadable) {
  auto r = renderTree(sphere(2, 10));
  std::string dir = ::testing::TempDir();
  for (auto fmt : {csg::MeshFormat::AsciiStl, csg::MeshFormat::BinaryStl, csg::MeshFormat::Off,
                   csg::MeshFormat::Obj}) {
    const char* ext[] = {"a.stl", "b.stl", "c.off", "d.obj"};
    std::string path = dir + "/csg3d_" + ext[static_cast<int>(fmt)];
    std::string err;
    ASSERT_TRUE(csg::writeMeshFile(r.mesh, path, fmt, &err)) << err;
    csg::Mesh back;
    ASSERT_TRUE(csg::readMeshFile(path, &back, &err)) << err;
    EXPECT_EQ(back.triangles.size(), r.mesh.triangles.size());
    EXPECT_NEAR(csg::meshVolume(back), csg::meshVolume(r.mesh), 1e-4);
  }
  std::string err;
  EXPECT_FALSE(
      csg::writeMeshFile(r.mesh, "/nonexistent-dir/x.stl", csg::MeshFormat::AsciiStl, &err));
  EXPECT_FALSE(err.empty());
}

// Runs openscad on `scad` and returns its STL text ("" when openscad is missing).
std::string openscadStl(const std::string& scad) {
  if (std::system("command -v openscad >/dev/null 2>&1") != 0) return "";
  std::string dir = ::testing::TempDir();
  std::string in = dir + "/csg3d_oracle.scad", out = dir + "/csg3d_oracle.stl";
  std::ofstream(in) << scad;
  std::string cmd = "openscad -o " + out + " " + in + " >/dev/null 2>&1";
  if (std::system(cmd.c_str()) != 0) return "";
  std::ifstream f(out);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

std::multiset<std::string> vertexLines(const std::string& stl) {
  std::multiset<std::string> out;
  std::istringstream in(stl);
  std::string line;
  while (std::getline(in, line)) {
    if (line.find("vertex") != std::string::npos) out.insert(line);
  }
  return out;
}

// Our tessellation prints the same vertex lines (6 significant digits, openscad's layout),
// and the same number of facets, as openscad's STL; only the triangulation of polygonal
// faces (libtess2 in openscad) can pair them differently.
TEST(Export, AsciiStlMatchesOpenscadVertexText) {
  struct Case {
    NodePtr tree;
    const char* scad;
  } cases[] = {
      {cube(1, 2, 3), "cube([1, 2, 3]);"},
      {sphere(1, 6), "sphere(r = 1, $fn = 6);"},
      {sphere(3, 7), "sphere(r = 3, $fn = 7);"},
  };
  for (const auto& c : cases) {
    std::string theirs = openscadStl(c.scad);
    if (theirs.empty()) GTEST_SKIP() << "openscad not available";
    std::string ours = csg::formatMesh(renderTree(c.tree).mesh, csg::MeshFormat::AsciiStl);
    EXPECT_EQ(ours.substr(0, 21), theirs.substr(0, 21));
    EXPECT_EQ(ours.substr(ours.size() - 24), theirs.substr(theirs.size() - 24));
    auto a = vertexLines(ours), b = vertexLines(theirs);
    EXPECT_EQ(a.size(), b.size()) << c.scad;
    std::set<std::string> ua(a.begin(), a.end()), ub(b.begin(), b.end());
    EXPECT_EQ(ua, ub) << c.scad;
  }
}

}  // namespace
