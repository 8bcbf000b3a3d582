// rotate_extrude as OpenSCAD 2021.01: the profile (x >= 0 or x <= 0) revolved about z in
// `fragments = max(fragments(max |x|) * |angle| / 360, 1)` steps (truncated). A full turn
// starts on the -X axis (openscad's legacy placement, ring j at -90 + 360 j / n degrees in its
// sin/cos convention); a partial one starts on +X and gets the triangulated profile as caps.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "twod.h"

namespace csg {

namespace {

bool sameVec(const Vec3& a, const Vec3& b) { return a[0] == b[0] && a[1] == b[1] && a[2] == b[2]; }

void addTriangle(PolyMesh* m, const Vec3& a, const Vec3& b, const Vec3& c) {
  if (sameVec(a, b) || sameVec(b, c) || sameVec(a, c)) return;
  m->faces.push_back({a, b, c});
}

// The profile point (x, y) at openscad's ring angle `a`.
Vec3 onRing(const Vec2& v, double a) { return {v[0] * sinDeg(a), v[0] * cosDeg(a), v[1]}; }

}  // namespace

bool rotateExtrude(const Polygon2& poly, const RotateExtrudeParams& p, PolyMesh* out,
                   std::string* error) {
  out->faces.clear();
  if (p.angle == 0) return true;
  double minX = 0, maxX = 0;
  for (const auto& o : poly.outlines) {
    for (const auto& v : o.points) {
      minX = std::min(minX, v[0]);
      maxX = std::max(maxX, v[0]);
      if (maxX - minX > maxX && maxX - minX > std::fabs(minX)) {
        char buf[160];
        std::snprintf(buf, sizeof buf,
                      "ERROR: all points for rotate_extrude() must have the same X coordinate "
                      "sign (range is %.2f -> %.2f)",
                      minX, maxX);
        *error = buf;
        return false;
      }
    }
  }
  const bool full = p.angle == 360;
  const int fragments = std::min(
      kMaxFragments,
      int(std::max(fragmentsFromR(maxX - minX, p.fn, p.fs, p.fa) * std::fabs(p.angle) / 360, 1.0)));
  // Direction of the sweep around +z: partial turns go from +X by `angle` (counter-clockwise
  // for a positive angle), the full turn's rings go clockwise.
  const bool ccw = full ? false : p.angle > 0;
  auto ringAngle = [&](int j) {
    return full ? -90 + (j % fragments) * 360.0 / fragments : 90 - j * p.angle / fragments;
  };
  const int rings = full ? fragments : fragments + 1;

  // Outer outlines counter-clockwise, holes clockwise (in the profile's own x/y).
  const Polygon2 profile = orientedOutlines(poly);

  for (const Outline2& outline : profile.outlines) {
    const std::vector<Vec2>& o = outline.points;
    std::vector<std::vector<Vec3>> ring(rings, std::vector<Vec3>(o.size()));
    for (int j = 0; j < rings; ++j)
      for (size_t i = 0; i < o.size(); ++i) ring[j][i] = onRing(o[i], ringAngle(j));
    for (int j = 0; j < fragments; ++j) {
      const auto& r0 = ring[j];
      const auto& r1 = ring[(j + 1) % rings];
      for (size_t i = 0; i < o.size(); ++i) {
        const size_t n = (i + 1) % o.size();
        // Split along r0[i] - r1[n], as openscad.
        if (ccw) {
          addTriangle(out, r0[i], r1[i], r1[n]);
          addTriangle(out, r0[i], r1[n], r0[n]);
        } else {
          addTriangle(out, r0[i], r0[n], r1[n]);
          addTriangle(out, r0[i], r1[n], r1[i]);
        }
      }
    }
  }

  if (!full) {
    Polygon2 oriented;
    for (const Outline2& outline : profile.outlines) {
      const std::vector<Vec2>& o = outline.points;
      double a = 0;
      for (size_t i = 0; i < o.size(); ++i)
        a += o[i][0] * o[(i + 1) % o.size()][1] - o[(i + 1) % o.size()][0] * o[i][1];
      oriented.outlines.push_back({o, a > 0});
    }
    std::vector<Vec2> verts;
    std::vector<std::array<int, 3>> tris;
    triangulate(oriented, &verts, &tris);
    const double a0 = ringAngle(0), a1 = ringAngle(fragments);
    for (const auto& t : tris) {
      const Vec3 s0 = onRing(verts[t[0]], a0), s1 = onRing(verts[t[1]], a0),
                 s2 = onRing(verts[t[2]], a0);
      const Vec3 e0 = onRing(verts[t[0]], a1), e1 = onRing(verts[t[1]], a1),
                 e2 = onRing(verts[t[2]], a1);
      if (ccw) {
        addTriangle(out, s0, s1, s2);
        addTriangle(out, e0, e2, e1);
      } else {
        addTriangle(out, s0, s2, s1);
        addTriangle(out, e0, e1, e2);
      }
    }
  }
  orientOutward(out);
  return true;
}

}  // namespace csg
