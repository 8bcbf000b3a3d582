// 2D booleans, offsets, hull and minkowski against openscad 2021.01 (unit-height prisms).
#include "oracle.h"

using namespace csg;
using namespace csg2d_test;

namespace {

Polygon2 moved(const Polygon2& p, double dx, double dy) {
  Mat4 m = identity4();
  m[0][3] = dx;
  m[1][3] = dy;
  return transformPolygon(p, m);
}

Polygon2 offsetR(const Polygon2& p, double r, double fn = 0, double fa = 12, double fs = 2) {
  const int n = fragmentsFromR(std::fabs(r), fn, fs, fa);
  return offsetPolygon(p, r, ClipperLib::jtRound, 1000000.0,
                       std::fabs(r) * (1 - cosDeg(180.0 / n)));
}

Polygon2 offsetDelta(const Polygon2& p, double d, bool chamfer) {
  return offsetPolygon(p, d, chamfer ? ClipperLib::jtSquare : ClipperLib::jtMiter, 1000000.0, 0);
}

}  // namespace

TEST(Boolean2D, UnionDifferenceIntersection) {
  REQUIRE_OPENSCAD();
  const Polygon2 a = makeSquare(10, 10, false), b = moved(makeCircle(4, 20), 10, 5);
  const Polygon2 c = moved(makeSquare(2, 2, false), 4, 4);
  expectSameSolid("linear_extrude(1) union() { square(10); translate([10,5]) circle(4, $fn=20); }",
                  prism(clipperBoolean(BoolOp::Union, {&a, &b})));
  expectSameSolid(
      "linear_extrude(1) difference() { square(10); translate([10,5]) circle(4, $fn=20); "
      "translate([4,4]) square(2); }",
      prism(clipperBoolean(BoolOp::Difference, {&a, &b, &c})));
  expectSameSolid(
      "linear_extrude(1) intersection() { square(10); translate([10,5]) circle(4, $fn=20); }",
      prism(clipperBoolean(BoolOp::Intersection, {&a, &b})));
  const Polygon2 d = moved(makeSquare(10, 10, false), 3, -2);
  expectSameSolid(
      "linear_extrude(1) intersection() { square(10); translate([10,5]) circle(4, $fn=20); "
      "translate([3,-2]) square(10); }",
      prism(clipperBoolean(BoolOp::Intersection, {&a, &b, &d})));
  // A hole: outer counter-clockwise, hole clockwise.
  const Polygon2 h = clipperBoolean(BoolOp::Difference, {&a, &c});
  ASSERT_EQ(h.outlines.size(), 2u);
  int holes = 0;
  for (const auto& o : h.outlines) {
    EXPECT_EQ(o.positive, signedArea(o.points) > 0);
    holes += !o.positive;
  }
  EXPECT_EQ(holes, 1);
  EXPECT_NEAR(polygonArea(h), 96, 1e-9);
}

TEST(Boolean2D, MirroredShapesKeepTheirHoles) {
  REQUIRE_OPENSCAD();
  const Polygon2 a = makeSquare(4, 4, false), c = moved(makeSquare(1, 1, false), 1, 1);
  Mat4 mirror = identity4();
  mirror[0][0] = -1;
  const Polygon2 m = transformPolygon(clipperBoolean(BoolOp::Difference, {&a, &c}), mirror);
  const Polygon2 other = makeSquare(1, 1, false);
  expectSameSolid(
      "linear_extrude(1) union() { mirror([1,0]) difference() { square(4); translate([1,1]) "
      "square(1); } square(1); }",
      prism(clipperBoolean(BoolOp::Union, {&m, &other})));
}

TEST(Offset2D, RoundDeltaChamfer) {
  REQUIRE_OPENSCAD();
  const Polygon2 sq = makeSquare(10, 10, false);
  Polygon2 tri;
  tri.outlines.push_back({{{0, 0}, {10, 0}, {0, 3}}, true});
  tri.sanitized = false;
  const Polygon2 t = sanitize(tri);
  expectSameSolid("linear_extrude(1) offset(r=2) square(10);", prism(offsetR(sq, 2)));
  expectSameSolid("linear_extrude(1) offset(r=2, $fn=7) square(10);", prism(offsetR(sq, 2, 7)));
  expectSameSolid("linear_extrude(1) offset(r=1.5, $fa=3, $fs=0.2) square(10);",
                  prism(offsetR(sq, 1.5, 0, 3, 0.2)));
  expectSameSolid("linear_extrude(1) offset(r=-2) square(10);", prism(offsetR(sq, -2)));
  expectSameSolid("linear_extrude(1) offset(delta=1) polygon([[0,0],[10,0],[0,3]]);",
                  prism(offsetDelta(t, 1, false)));
  expectSameSolid("linear_extrude(1) offset(delta=1, chamfer=true) polygon([[0,0],[10,0],[0,3]]);",
                  prism(offsetDelta(t, 1, true)));
  expectSameSolid("linear_extrude(1) offset(delta=-0.5) polygon([[0,0],[10,0],[0,3]]);",
                  prism(offsetDelta(t, -0.5, false)));
  // Shrinking past the inradius leaves nothing.
  EXPECT_TRUE(offsetR(sq, -6).outlines.empty());
}

TEST(Hull2D, ConvexHullOfChildren) {
  REQUIRE_OPENSCAD();
  const Polygon2 a = makeCircle(3, 12), b = moved(makeSquare(2, 2, false), 10, 4);
  expectSameSolid("linear_extrude(1) hull() { circle(3, $fn=12); translate([10,4]) square(2); }",
                  prism(convexHull({&a, &b})));
}

TEST(Minkowski2D, SquarePlusCircle) {
  REQUIRE_OPENSCAD();
  const Polygon2 a = makeSquare(10, 5, false), b = makeCircle(1, 8);
  // The sum is the same region; openscad may keep more collinear vertices, so compare the
  // measures only.
  expectSameSolid("linear_extrude(1) minkowski() { square([10,5]); circle(1, $fn=8); }",
                  prism(minkowskiPolygons({&a, &b})), 1e-5, false);
}

TEST(Resize2D, NewsizeAndAuto) {
  REQUIRE_OPENSCAD();
  auto node = [](std::vector<double> size, bool autoAll) {
    scad::Node n;
    n.name = "resize";
    std::vector<scad::Param> s;
    for (double d : size) s.push_back(scad::Param::makeNumber(d));
    std::vector<scad::Param> a(3, scad::Param::makeBool(autoAll));
    n.params = {{"newsize", scad::Param::makeList(s)}, {"auto", scad::Param::makeList(a)}};
    return n;
  };
  const Geometry c = Geometry::of(makeCircle(2, 10));
  const Geometry r = resize2D(node({8, 0, 0}, true), c);
  ASSERT_TRUE(r.is2D());
  expectSameSolid("linear_extrude(1) resize([8,0], auto=true) circle(2, $fn=10);", prism(*r.poly2));
  const Geometry s = resize2D(node({3, 6, 0}, false), Geometry::of(makeSquare(4, 2, false)));
  expectSameSolid("linear_extrude(1) resize([3,6]) square([4,2]);", prism(*s.poly2));
  const Geometry k = resize2D(node({0, 6, 0}, false), Geometry::of(makeSquare(4, 2, false)));
  expectSameSolid("linear_extrude(1) resize([0,6]) square([4,2]);", prism(*k.poly2));
}
