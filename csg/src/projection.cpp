// projection(): cut=false unites every face projected on z=0 (each face oriented upward, non-zero
// fill, strictly simple output, as openscad 2021.01); cut=true is the section of the solid by
// the plane z=0, which openscad computes as a Nef intersection — here from the mesh: faces
// crossing the plane give oriented segments (a vertex exactly on the plane counts as above it,
// so a shared edge is cut once), chained into loops, united with the faces lying in the plane
// (openscad keeps those too: a cube resting on z=0 or hanging from it cuts to its face).
#include <cmath>
#include <map>

#include "clipper_ops.h"
#include "tessellate.h"
#include "twod.h"

namespace csg {

namespace {

using ClipperLib::IntPoint;
using ClipperLib::Path;
using ClipperLib::Paths;

IntPoint toInt(double x, double y) {
  return IntPoint(ClipperLib::cInt(x * kClipperScale), ClipperLib::cInt(y * kClipperScale));
}

Path faceToPath(const std::vector<Vec3>& f) {
  Path p;
  for (const auto& v : f) p.push_back(toInt(v[0], v[1]));
  if (!ClipperLib::Orientation(p)) std::reverse(p.begin(), p.end());
  return p;
}

// The point where edge a-b crosses z=0, computed from the endpoints in a fixed order so the
// two faces sharing the edge get the same point.
IntPoint crossing(Vec3 a, Vec3 b) {
  if (b < a) std::swap(a, b);
  const double t = a[2] / (a[2] - b[2]);
  return toInt(a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]));
}

bool operator<(const IntPoint& a, const IntPoint& b) {
  return a.X < b.X || (a.X == b.X && a.Y < b.Y);
}

struct PointLess {
  bool operator()(const IntPoint& a, const IntPoint& b) const { return a < b; }
};

// The section by z=0 in doubles: false when a face lies in the plane or the segments do not
// close into loops (the caller then goes through Clipper).
bool exactSection(const PolyMesh& mesh, Polygon2* out) {
  std::multimap<Vec2, Vec2> next;
  for (const auto& f : mesh.faces) {
    if (f.size() < 3) continue;
    bool allZero = true;
    for (const auto& v : f) allZero = allZero && v[2] == 0;
    if (allZero) return false;
    const Vec3 normal = newellNormal(f);
    const double nx = normal[0], ny = normal[1];
    std::vector<Vec2> hits;
    for (size_t i = 0; i < f.size(); ++i) {
      Vec3 a = f[i], b = f[(i + 1) % f.size()];
      if ((a[2] >= 0) == (b[2] >= 0)) continue;
      if (b < a) std::swap(a, b);
      const double t = a[2] / (a[2] - b[2]);
      hits.push_back({a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])});
    }
    if (hits.size() != 2 || hits[0] == hits[1]) continue;
    const double dx = hits[1][0] - hits[0][0], dy = hits[1][1] - hits[0][1];
    if (dx * -ny + dy * nx < 0) std::swap(hits[0], hits[1]);
    next.insert({hits[0], hits[1]});
  }
  out->outlines.clear();
  out->sanitized = true;
  while (!next.empty()) {
    auto it = next.begin();
    const Vec2 start = it->first;
    Outline2 loop;
    loop.points.push_back(start);
    Vec2 at = it->second;
    next.erase(it);
    while (at != start) {
      loop.points.push_back(at);
      auto n = next.find(at);
      if (n == next.end()) return false;
      at = n->second;
      next.erase(n);
    }
    if (loop.points.size() < 3) continue;
    loop.positive = signedArea(loop.points) > 0;
    out->outlines.push_back(std::move(loop));
  }
  return true;
}

}  // namespace

Polygon2 projectMesh(const PolyMesh& mesh, bool cut) {
  Paths paths;
  if (!cut) {
    for (const auto& f : mesh.faces) {
      if (f.size() < 3) continue;
      Path p = faceToPath(f);
      // Each face is first united on its own, as openscad does, so degenerate (vertical)
      // faces vanish and the main union sees clean, upward paths.
      Polygon2 single = unionPathsNonZero({p}, false);
      Paths clean = toClipper(single);
      paths.insert(paths.end(), clean.begin(), clean.end());
    }
    return unionPathsNonZero(paths, true);
  }

  // openscad's cut is an exact Nef section that never visits Clipper: when no face lies in
  // the plane, the chained loops are the result, at full precision and with every crossing
  // point kept.
  if (Polygon2 exact; exactSection(mesh, &exact)) return exact;

  std::multimap<IntPoint, IntPoint, PointLess> next;
  for (const auto& f : mesh.faces) {
    if (f.size() < 3) continue;
    bool allZero = true;
    for (const auto& v : f) allZero = allZero && v[2] == 0;
    if (allZero) {
      paths.push_back(faceToPath(f));
      continue;
    }
    // Newell normal for the direction of the section segment: material on its left.
    const Vec3 normal = newellNormal(f);
    const double nx = normal[0], ny = normal[1];
    std::vector<IntPoint> hits;
    for (size_t i = 0; i < f.size(); ++i) {
      const Vec3 &a = f[i], &b = f[(i + 1) % f.size()];
      if ((a[2] >= 0) != (b[2] >= 0)) hits.push_back(crossing(a, b));
    }
    if (hits.size() != 2 || (hits[0].X == hits[1].X && hits[0].Y == hits[1].Y)) continue;
    // Tangent (-ny, nx) keeps the outward side on the right.
    const double dx = double(hits[1].X - hits[0].X), dy = double(hits[1].Y - hits[0].Y);
    if (dx * -ny + dy * nx < 0) std::swap(hits[0], hits[1]);
    next.insert({hits[0], hits[1]});
  }
  // Chain the segments into closed loops.
  while (!next.empty()) {
    auto it = next.begin();
    const IntPoint start = it->first;
    Path loop{start};
    IntPoint at = it->second;
    next.erase(it);
    while (!(at.X == start.X && at.Y == start.Y)) {
      loop.push_back(at);
      auto n = next.find(at);
      if (n == next.end()) break;
      at = n->second;
      next.erase(n);
    }
    if (loop.size() >= 3) paths.push_back(loop);
  }
  return unionPathsNonZero(paths, true);
}

}  // namespace csg
