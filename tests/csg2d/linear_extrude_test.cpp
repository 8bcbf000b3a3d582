// linear_extrude against openscad 2021.01: slice counts (with and without `slices`), twist,
// scalar and vector scale, center, and the caps of shapes with holes.
#include "oracle.h"

using namespace csg;
using namespace csg2d_test;

namespace {

struct Case {
  const char* scad;  // openscad source of the same extrusion
  Polygon2 shape;
  LinearExtrudeParams p;
};

LinearExtrudeParams le(double h, double twist = 0, bool hasTwist = false, Vec2 scale = {1, 1},
                       int slices = 0, bool center = false, double fn = 0) {
  LinearExtrudeParams p;
  p.height = h;
  p.twist = twist;
  p.hasTwist = hasTwist;
  p.scale = scale;
  p.slices = slices;
  p.center = center;
  p.fn = fn;
  return p;
}

Polygon2 ring() {
  // square(10, center=true) minus circle(3, $fn=12): one hole.
  Polygon2 outer = makeSquare(10, 10, true), hole = makeCircle(3, 12);
  return clipperBoolean(BoolOp::Difference, {&outer, &hole});
}

}  // namespace

TEST(LinearExtrude, MatchesOpenscad) {
  REQUIRE_OPENSCAD();
  const Polygon2 sq = makeSquare(5, 5, false);
  const Polygon2 c = makeCircle(4, 16);
  const std::vector<Case> cases = {
      {"linear_extrude(height=10) square(5);", sq, le(10)},
      {"linear_extrude(height=10, center=true) square(5);", sq, le(10, 0, false, {1, 1}, 0, true)},
      {"linear_extrude(height=10, twist=90) square(5);", sq, le(10, 90, true)},
      {"linear_extrude(height=10, twist=-90) square(5);", sq, le(10, -90, true)},
      {"linear_extrude(height=10, twist=30) square(5);", sq, le(10, 30, true)},
      {"linear_extrude(height=10, twist=720) square(5);", sq, le(10, 720, true)},
      {"linear_extrude(height=10, twist=360, $fn=10) square(5);", sq,
       le(10, 360, true, {1, 1}, 0, false, 10)},
      {"linear_extrude(height=10, twist=360, $fn=1) square(5);", sq,
       le(10, 360, true, {1, 1}, 0, false, 1)},
      {"linear_extrude(height=10, twist=90, slices=5) square(5);", sq, le(10, 90, true, {1, 1}, 5)},
      {"linear_extrude(height=10, scale=2) square(5);", sq, le(10, 0, false, {2, 2})},
      {"linear_extrude(height=10, scale=[2,1]) square(5);", sq, le(10, 0, false, {2, 1})},
      {"linear_extrude(height=10, scale=[2,1], $fn=10) square(5);", sq,
       le(10, 0, false, {2, 1}, 0, false, 10)},
      {"linear_extrude(height=10, scale=0) square(5);", sq, le(10, 0, false, {0, 0})},
      {"linear_extrude(height=10, twist=90, scale=0) square(5);", sq, le(10, 90, true, {0, 0})},
      {"linear_extrude(height=10, twist=90, scale=2) square(5);", sq, le(10, 90, true, {2, 2})},
      {"linear_extrude(height=10, twist=360, scale=0.5) square(5);", sq,
       le(10, 360, true, {0.5, 0.5})},
      {"linear_extrude(height=10, twist=360, scale=3) square(5);", sq, le(10, 360, true, {3, 3})},
      {"linear_extrude(height=10, twist=400, scale=0.5) square(5);", sq,
       le(10, 400, true, {0.5, 0.5})},
      {"linear_extrude(height=10, twist=90, scale=[2,1]) square(5);", sq, le(10, 90, true, {2, 1})},
      {"linear_extrude(height=3, twist=120, scale=[0.5,1.5]) circle(4, $fn=16);", c,
       le(3, 120, true, {0.5, 1.5})},
      {"linear_extrude(height=5, twist=-45) difference() { square(10, center=true); "
       "circle(3, $fn=12); }",
       ring(), le(5, -45, true)},
      {"linear_extrude(height=5, scale=[1.5,0.5]) difference() { square(10, center=true); "
       "circle(3, $fn=12); }",
       ring(), le(5, 0, false, {1.5, 0.5})},
  };
  for (const auto& k : cases) expectSameSolid(k.scad, linearExtrude(k.shape, k.p));
}

TEST(LinearExtrude, SliceRules) {
  const Polygon2 sq = makeSquare(5, 5, false);
  // Numbers measured with openscad 2021.01 (they are re-checked live in MatchesOpenscad).
  EXPECT_EQ(linearExtrudeSlices(sq, le(10)), 1);
  EXPECT_EQ(linearExtrudeSlices(sq, le(10, 90, true, {1, 1}, 7)), 7);
  EXPECT_GE(linearExtrudeSlices(sq, le(10, 360, true, {1, 1}, 0, false, 1)), 3);  // twist/120
}

TEST(LinearExtrude, ClosedAndOutward) {
  const Polygon2 r = ring();
  const PolyMesh m = linearExtrude(r, le(5, 60, true, {0.7, 0.7}));
  const Stats s = statsOf(m);
  EXPECT_GT(s.volume, 0);
  // Every directed edge appears once and its reverse once: a closed, consistently oriented mesh.
  std::map<std::pair<std::string, std::string>, int> edges;
  for (const auto& f : m.faces) {
    for (size_t i = 0; i < f.size(); ++i) {
      const auto& a = f[i];
      const auto& b = f[(i + 1) % f.size()];
      const std::string ka = key6(a[0]) + "," + key6(a[1]) + "," + key6(a[2]);
      const std::string kb = key6(b[0]) + "," + key6(b[1]) + "," + key6(b[2]);
      edges[{ka, kb}]++;
    }
  }
  for (const auto& [e, n] : edges) {
    EXPECT_EQ(n, 1);
    EXPECT_EQ(edges.count({e.second, e.first}), 1u);
  }
}
