// square, circle and polygon as OpenSCAD 2021.01 builds them. square and circle come out
// sanitized with exact double coordinates (they never visit Clipper on their own); polygon is
// left unsanitized so the caller runs it through Clipper's even-odd union, as openscad does.
#include <cmath>

#include "twod.h"

namespace csg {

Polygon2 makeSquare(double x, double y, bool center) {
  Polygon2 p;
  p.sanitized = true;
  if (!(x > 0 && y > 0 && std::isfinite(x) && std::isfinite(y))) return p;
  const double x0 = center ? -x / 2 : 0, y0 = center ? -y / 2 : 0;
  const double x1 = center ? x / 2 : x, y1 = center ? y / 2 : y;
  p.outlines.push_back({{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}, true});
  return p;
}

Polygon2 makeCircle(double r, int fragments) {
  Polygon2 p;
  p.sanitized = true;
  if (!(r > 0 && std::isfinite(r)) || fragments < 3) return p;
  Outline2 o;
  o.points.reserve(fragments);
  for (int i = 0; i < fragments; ++i) {
    const double phi = 360.0 * i / fragments;
    o.points.push_back({r * cosDeg(phi), r * sinDeg(phi)});
  }
  p.outlines.push_back(std::move(o));
  return p;
}

namespace {

bool vec2Of(const scad::Param& v, Vec2* out) {
  if (v.kind != scad::Param::Kind::List || v.list.size() != 2) return false;
  for (int i = 0; i < 2; ++i) {
    if (v.list[i].kind != scad::Param::Kind::Number) return false;
    (*out)[i] = v.list[i].number;
  }
  return true;
}

}  // namespace

Polygon2 makePolygon(const scad::Node& node, const Warn& warn) {
  Polygon2 p;
  p.sanitized = false;
  const scad::Param* points = node.param("points");
  if (!points || points->kind != scad::Param::Kind::List) return p;
  std::vector<Vec2> pts(points->list.size());
  for (size_t i = 0; i < pts.size(); ++i) {
    if (!vec2Of(points->list[i], &pts[i])) {
      warn("ERROR: Unable to convert points[" + std::to_string(i) + "] = " +
           paramText(points->list[i]) + " to a vec2 of numbers" + locationSuffix(node.loc));
      return p;
    }
  }
  const scad::Param* paths = node.param("paths");
  if (!paths || paths->kind != scad::Param::Kind::List) {
    if (!pts.empty()) p.outlines.push_back({pts, true});
    return p;
  }
  for (size_t i = 0; i < paths->list.size(); ++i) {
    const scad::Param& path = paths->list[i];
    if (path.kind != scad::Param::Kind::List) continue;
    Outline2 o;
    for (size_t j = 0; j < path.list.size(); ++j) {
      const scad::Param& index = path.list[j];
      // openscad gives up on the whole polygon, silently, at a non-number index.
      if (index.kind != scad::Param::Kind::Number) return Polygon2{};
      const double d = index.number;
      if (d >= 0 && d < double(pts.size())) {
        o.points.push_back(pts[size_t(d)]);
      } else {
        warn("WARNING: Point index " + paramText(index) + " is out of bounds (from paths[" +
             std::to_string(i) + "][" + std::to_string(j) + "])" + locationSuffix(node.loc));
      }
    }
    if (!o.points.empty()) p.outlines.push_back(std::move(o));
  }
  return p;
}

}  // namespace csg
