// The 2D hooks driven through csg::render on hand-built node trees (parameters as the
// interpreter's .csg dump names them): parameter parsing, guards against runaway extrusions.
#include <chrono>

#include "csg/csg.h"
#include "oracle.h"

using namespace csg;
using namespace csg2d_test;

namespace {

scad::Param num(double d) { return scad::Param::makeNumber(d); }
scad::Param vec(std::vector<double> v) {
  std::vector<scad::Param> l;
  for (double d : v) l.push_back(num(d));
  return scad::Param::makeList(l);
}

scad::NodePtr node(std::string name, std::vector<std::pair<std::string, scad::Param>> params,
                   std::vector<scad::NodePtr> children = {}) {
  auto n = std::make_shared<scad::Node>();
  n->name = std::move(name);
  n->params = std::move(params);
  n->children = std::move(children);
  return n;
}

scad::NodePtr root(std::vector<scad::NodePtr> children) {
  auto r = node("group", {}, std::move(children));
  r->isRoot = true;
  return r;
}

scad::NodePtr circle(double r, double fn) {
  return node("circle", {{"$fn", num(fn)}, {"$fa", num(12)}, {"$fs", num(2)}, {"r", num(r)}});
}

Stats statsOfMesh(const Mesh& m) {
  PolyMesh p;
  for (const auto& t : m.triangles)
    p.faces.push_back({m.vertices[t[0]], m.vertices[t[1]], m.vertices[t[2]]});
  return statsOf(p);
}

}  // namespace

TEST(Eval2D, NodeParametersAsTheDumpPrintsThem) {
  REQUIRE_OPENSCAD();
  // linear_extrude(height = 6, center = true, convexity = 1, twist = -30, slices = 3,
  //   scale = [1.5, 0.5]) offset(delta = 0.5, chamfer = true) polygon(...)
  auto poly =
      node("polygon", {{"points", scad::Param::makeList({vec({0, 0}), vec({4, 0}), vec({4, 1}),
                                                         vec({1, 1}), vec({1, 3}), vec({0, 3})})},
                       {"paths", scad::Param()},
                       {"convexity", num(1)}});
  auto off =
      node("offset", {{"delta", num(0.5)}, {"chamfer", scad::Param::makeBool(true)}}, {poly});
  auto le = node("linear_extrude",
                 {{"height", num(6)},
                  {"center", scad::Param::makeBool(true)},
                  {"convexity", num(1)},
                  {"twist", num(-30)},
                  {"slices", num(3)},
                  {"scale", vec({1.5, 0.5})}},
                 {off});
  std::vector<std::string> lines;
  const RenderResult r = render(*root({le}), [&](const std::string& l) { lines.push_back(l); });
  ASSERT_EQ(r.dimension, 3);
  Stats theirs;
  ASSERT_TRUE(
      openscadStl("linear_extrude(height=6, center=true, twist=-30, slices=3, scale=[1.5,0.5]) "
                  "offset(delta=0.5, chamfer=true) polygon([[0,0],[4,0],[4,1],[1,1],[1,3],[0,3]]);",
                  &theirs));
  const Stats mine = statsOfMesh(r.mesh);
  EXPECT_EQ(mine.vertices, theirs.vertices);
  EXPECT_EQ(mine.facets, theirs.facets);
  EXPECT_LT(rel(mine.volume, theirs.volume), 1e-5);
}

TEST(Eval2D, RunawayExtrusionsAreRefusedQuickly) {
  std::vector<std::string> lines;
  const auto t0 = std::chrono::steady_clock::now();
  auto le =
      node("linear_extrude", {{"height", num(1)}, {"twist", num(1e12)}, {"scale", vec({1, 1})}},
           {circle(1, 5000)});
  const RenderResult r = render(*root({le}), [&](const std::string& l) { lines.push_back(l); });
  EXPECT_EQ(r.dimension, 0);
  ASSERT_FALSE(lines.empty());
  EXPECT_NE(lines.back().find("linear_extrude() would create"), std::string::npos) << lines.back();
  auto re = node("rotate_extrude", {{"angle", num(360)}, {"$fn", num(1e9)}},
                 {node("multmatrix",
                       {{"", scad::Param::makeList({vec({1, 0, 0, 5}), vec({0, 1, 0, 0}),
                                                    vec({0, 0, 1, 0}), vec({0, 0, 0, 1})})}},
                       {circle(1, 5000)})});
  lines.clear();
  const RenderResult r2 = render(*root({re}), [&](const std::string& l) { lines.push_back(l); });
  EXPECT_EQ(r2.dimension, 0);
  ASSERT_FALSE(lines.empty());
  EXPECT_NE(lines.back().find("rotate_extrude() would create"), std::string::npos) << lines.back();
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 10.0);
}

TEST(Eval2D, IntersectionWithAnEmptyOperandIsEmpty) {
  auto sq0 = node("square", {{"size", vec({0, 0})}, {"center", scad::Param::makeBool(false)}});
  auto sq = node("square", {{"size", vec({10, 10})}, {"center", scad::Param::makeBool(false)}});
  const RenderResult r = render(*root({node("intersection", {}, {sq, sq0})}), nullptr);
  EXPECT_EQ(r.dimension, 0);  // openscad: "Current top level object is empty."
  const RenderResult u = render(*root({node("union", {}, {sq, sq0})}), nullptr);
  EXPECT_EQ(u.dimension, 2);
}
