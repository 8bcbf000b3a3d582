// rotate_extrude against openscad 2021.01: full and partial angles, negative angles, profiles
// on the -x side, holes, and the mixed-sign error text.
#include "oracle.h"

using namespace csg;
using namespace csg2d_test;

namespace {

RotateExtrudeParams re(double angle, double fn = 0, double fa = 12, double fs = 2) {
  RotateExtrudeParams p;
  p.angle = angle;
  p.fn = fn;
  p.fa = fa;
  p.fs = fs;
  return p;
}

Polygon2 moved(const Polygon2& p, double dx, double dy) {
  Mat4 m = identity4();
  m[0][3] = dx;
  m[1][3] = dy;
  return transformPolygon(p, m);
}

PolyMesh revolve(const Polygon2& p, const RotateExtrudeParams& rp) {
  PolyMesh m;
  std::string err;
  EXPECT_TRUE(rotateExtrude(p, rp, &m, &err)) << err;
  return m;
}

}  // namespace

TEST(RotateExtrude, MatchesOpenscad) {
  REQUIRE_OPENSCAD();
  const Polygon2 sq = moved(makeSquare(1, 1, false), 10, 0);
  const Polygon2 c = moved(makeCircle(1, 10), 3, 0);
  Polygon2 outer = makeSquare(4, 4, false), hole = moved(makeSquare(2, 2, false), 1, 1);
  const Polygon2 framed = moved(clipperBoolean(BoolOp::Difference, {&outer, &hole}), 2, -2);
  struct Case {
    const char* scad;
    Polygon2 shape;
    RotateExtrudeParams p;
  } cases[] = {
      {"rotate_extrude($fs=1, $fa=0.01) translate([10,0]) square(1);", sq, re(360, 0, 0.01, 1)},
      {"rotate_extrude($fs=1, $fa=0.01, angle=90) translate([10,0]) square(1);", sq,
       re(90, 0, 0.01, 1)},
      {"rotate_extrude($fn=8, angle=-90) translate([10,0]) square(1);", sq, re(-90, 8)},
      {"rotate_extrude($fn=8, angle=1) translate([10,0]) square(1);", sq, re(1, 8)},
      {"rotate_extrude() translate([3,0]) circle(1, $fn=10);", c, re(360)},
      {"rotate_extrude(angle=270, $fn=24) translate([3,0]) circle(1, $fn=10);", c, re(270, 24)},
      {"rotate_extrude($fn=8) translate([-11,0]) square(1);",
       moved(makeSquare(1, 1, false), -11, 0), re(360, 8)},
      {"rotate_extrude($fn=8, angle=100) translate([-11,0]) square(1);",
       moved(makeSquare(1, 1, false), -11, 0), re(100, 8)},
      {"rotate_extrude($fn=12) translate([2,-2]) difference() { square(4); translate([1,1]) "
       "square(2); }",
       framed, re(360, 12)},
      {"rotate_extrude($fn=12, angle=200) translate([2,-2]) difference() { square(4); "
       "translate([1,1]) square(2); }",
       framed, re(200, 12)},
      {"rotate_extrude($fn=16) square([2, 3]);", makeSquare(2, 3, false), re(360, 16)},
  };
  for (const auto& k : cases) {
    // A 1-degree wedge is thin: openscad's 6 printed digits move its volume by ~1.5e-5.
    const double tol = k.p.angle == 1 ? 1e-4 : 1e-5;
    expectSameSolid(k.scad, revolve(k.shape, k.p), tol);
  }
}

TEST(RotateExtrude, MixedSignIsAnError) {
  PolyMesh m;
  std::string err;
  EXPECT_FALSE(rotateExtrude(moved(makeSquare(2, 2, false), -1, 0), re(360), &m, &err));
  EXPECT_EQ(err,
            "ERROR: all points for rotate_extrude() must have the same X coordinate sign (range "
            "is -1.00 -> 1.00)");
  EXPECT_FALSE(rotateExtrude(moved(makeSquare(2, 2, false), -0.5, 0), re(360), &m, &err));
  EXPECT_EQ(err,
            "ERROR: all points for rotate_extrude() must have the same X coordinate sign (range "
            "is -0.50 -> 1.50)");
  EXPECT_TRUE(rotateExtrude(makeSquare(2, 2, false), re(0), &m, &err));
  EXPECT_TRUE(m.faces.empty());
}
