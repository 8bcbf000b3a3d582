// square, circle, polygon against openscad 2021.01 (as unit-height prisms).
#include "oracle.h"

using namespace csg;
using namespace csg2d_test;

namespace {

Polygon2 circleOf(double r, double fn, double fa, double fs) {
  return makeCircle(r, fragmentsFromR(r, fn, fs, fa));
}

scad::Param num(double d) { return scad::Param::makeNumber(d); }
scad::Param vec(std::vector<double> v) {
  std::vector<scad::Param> l;
  for (double d : v) l.push_back(num(d));
  return scad::Param::makeList(l);
}
scad::Param list(std::vector<scad::Param> l) { return scad::Param::makeList(std::move(l)); }

scad::Node polygonNode(scad::Param points, scad::Param paths) {
  scad::Node n;
  n.name = "polygon";
  n.params = {{"points", points}, {"paths", paths}, {"convexity", num(1)}};
  return n;
}

}  // namespace

TEST(Circle, FragmentCountsAndAreaMatchOpenscad) {
  REQUIRE_OPENSCAD();
  struct Case {
    double r, fn, fa, fs;
  } cases[] = {{1, 0, 12, 2},  {10, 0, 12, 2},  {10, 0, 5, 0.5}, {3, 7, 12, 2},
               {5, 0, 1, 0.1}, {0.5, 0, 12, 2}, {2, 3, 12, 2},   {100, 0, 12, 2}};
  for (const auto& c : cases) {
    char scad[160];
    std::snprintf(scad, sizeof scad, "linear_extrude(1) circle(r=%g, $fn=%g, $fa=%g, $fs=%g);", c.r,
                  c.fn, c.fa, c.fs);
    expectSameSolid(scad, prism(circleOf(c.r, c.fn, c.fa, c.fs)));
  }
}

TEST(Circle, VerticesAreOnTheCircleStartingOnX) {
  const Polygon2 p = makeCircle(2, 12);
  ASSERT_EQ(p.outlines.size(), 1u);
  ASSERT_EQ(p.outlines[0].points.size(), 12u);
  EXPECT_EQ(p.outlines[0].points[0][0], 2.0);
  EXPECT_EQ(p.outlines[0].points[0][1], 0.0);
  EXPECT_EQ(p.outlines[0].points[3][0], 0.0);  // exact at 90 degrees
  EXPECT_GT(polygonArea(p), 0);                // counter-clockwise
  EXPECT_TRUE(makeCircle(0, 12).outlines.empty());
  EXPECT_TRUE(makeCircle(-1, 12).outlines.empty());
}

TEST(Square, CenteredAndEmpty) {
  REQUIRE_OPENSCAD();
  expectSameSolid("linear_extrude(1) square([3, 2], center=true);", prism(makeSquare(3, 2, true)));
  expectSameSolid("linear_extrude(1) square([3, 2]);", prism(makeSquare(3, 2, false)));
  EXPECT_TRUE(makeSquare(0, 2, false).outlines.empty());
  EXPECT_TRUE(makeSquare(2, -1, false).outlines.empty());
}

TEST(Polygon, PathsWithHoleAndEvenOddOverlap) {
  REQUIRE_OPENSCAD();
  Warn quiet = [](const std::string&) {};
  const scad::Param pts = list({vec({0, 0}), vec({10, 0}), vec({10, 10}), vec({0, 10}), vec({2, 2}),
                                vec({8, 2}), vec({8, 8}), vec({2, 8})});
  const Polygon2 hole =
      sanitize(makePolygon(polygonNode(pts, list({vec({0, 1, 2, 3}), vec({4, 5, 6, 7})})), quiet));
  EXPECT_EQ(hole.outlines.size(), 2u);
  EXPECT_NEAR(polygonArea(hole), 100 - 36, 1e-9);
  expectSameSolid(
      "linear_extrude(1) polygon([[0,0],[10,0],[10,10],[0,10],[2,2],[8,2],[8,8],[2,8]],"
      "[[0,1,2,3],[4,5,6,7]]);",
      prism(hole));
  // Two overlapping squares as paths: even-odd leaves their symmetric difference.
  const scad::Param pts2 = list({vec({0, 0}), vec({10, 0}), vec({10, 10}), vec({0, 10}),
                                 vec({5, 5}), vec({15, 5}), vec({15, 15}), vec({5, 15})});
  const Polygon2 x =
      sanitize(makePolygon(polygonNode(pts2, list({vec({0, 1, 2, 3}), vec({4, 5, 6, 7})})), quiet));
  EXPECT_NEAR(polygonArea(x), 200 - 50, 1e-9);
  expectSameSolid(
      "linear_extrude(1) polygon([[0,0],[10,0],[10,10],[0,10],[5,5],[15,5],[15,15],[5,15]],"
      "[[0,1,2,3],[4,5,6,7]]);",
      prism(x));
}

TEST(Polygon, SelfIntersectingAndFixedPointScale) {
  REQUIRE_OPENSCAD();
  Warn quiet = [](const std::string&) {};
  // A bow tie splits in two triangles.
  const Polygon2 bow = sanitize(makePolygon(
      polygonNode(list({vec({0, 0}), vec({4, 4}), vec({4, 0}), vec({0, 4})}), scad::Param()),
      quiet));
  EXPECT_EQ(bow.outlines.size(), 2u);
  expectSameSolid("linear_extrude(1) polygon([[0,0],[4,4],[4,0],[0,4]]);", prism(bow));
  // 2^16 fixed point, truncated toward zero: 1e-4 becomes 6/65536 in openscad too.
  const Polygon2 tiny = sanitize(makePolygon(
      polygonNode(list({vec({0, 0}), vec({1e-4, 0}), vec({1.234e-5, 1e-4})}), scad::Param()),
      quiet));
  Stats theirs;
  ASSERT_TRUE(openscadStl("linear_extrude(1) polygon([[0,0],[1e-4,0],[1.234e-5,1e-4]]);", &theirs));
  const Stats mine = statsOf(prism(tiny));
  EXPECT_EQ(mine.vertices, theirs.vertices);
  EXPECT_NEAR(mine.bounds[3], theirs.bounds[3], 1e-10);  // 6 printed digits
  EXPECT_NEAR(mine.bounds[3], 6 / 65536.0, 1e-12);
}

TEST(Polygon, BadInputMessages) {
  std::vector<std::string> lines;
  Warn collect = [&](const std::string& l) { lines.push_back(l); };
  const scad::Param pts = list({vec({0, 0}), vec({1, 0}), vec({0, 1})});
  Polygon2 p = makePolygon(polygonNode(pts, list({vec({0, 1, 9, 2})})), collect);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(lines[0], "WARNING: Point index 9 is out of bounds (from paths[0][2])");
  EXPECT_EQ(outlineVertices(p), 3u);
  lines.clear();
  p = makePolygon(
      polygonNode(list({vec({0, 0}), scad::Param::makeString("a"), vec({1, 2, 3})}), scad::Param()),
      collect);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(lines[0], "ERROR: Unable to convert points[1] = \"a\" to a vec2 of numbers");
  EXPECT_TRUE(p.outlines.empty());
  // A non-number index drops the polygon silently, as openscad.
  lines.clear();
  p = makePolygon(
      polygonNode(pts, list({list({num(0), num(1), scad::Param::makeString("x"), num(2)})})),
      collect);
  EXPECT_TRUE(lines.empty());
  EXPECT_TRUE(p.outlines.empty());
}
