// Small 2D helpers shared by the 2D files: bounds, transforms, the convex hull, and the
// message formatting of locations and parameter values.
#include <algorithm>
#include <cmath>

#include "twod.h"

namespace scad {
// Number formatting of the interpreter (scad_values, interpreter/src/value.h), used so that
// parameter values in messages print exactly as openscad's echo prints them.
std::string formatNumber(double d);
}  // namespace scad

namespace csg {

std::string locationSuffix(const scad::ast::Location& loc) {
  const std::string& file = loc.fileName();
  if (file.empty()) return "";
  // openscad prints the main file's name relative to its own folder.
  const size_t slash = file.find_last_of('/');
  const std::string name = slash == std::string::npos ? file : file.substr(slash + 1);
  return " in file " + name + ", line " + std::to_string(loc.firstLine);
}

std::string paramText(const scad::Param& p) {
  switch (p.kind) {
    case scad::Param::Kind::Undef:
      return "undef";
    case scad::Param::Kind::Bool:
      return p.boolean ? "true" : "false";
    case scad::Param::Kind::Number:
      return scad::formatNumber(p.number);
    case scad::Param::Kind::String: {
      std::string s = "\"";
      for (char c : p.text) {
        if (c == '"' || c == '\\') s += '\\';
        s += c;
      }
      return s + "\"";
    }
    case scad::Param::Kind::List: {
      std::string s = "[";
      for (size_t i = 0; i < p.list.size(); ++i) s += (i ? ", " : "") + paramText(p.list[i]);
      return s + "]";
    }
  }
  return "undef";
}

BBox2 bbox2(const Polygon2& poly) {
  BBox2 b;
  for (const auto& o : poly.outlines) {
    for (const auto& v : o.points) {
      if (b.empty) {
        b.min = b.max = v;
        b.empty = false;
      }
      for (int i = 0; i < 2; ++i) {
        b.min[i] = std::min(b.min[i], v[i]);
        b.max[i] = std::max(b.max[i], v[i]);
      }
    }
  }
  return b;
}

Polygon2 transformPolygon(const Polygon2& poly, const Mat4& m) {
  Polygon2 out = poly;
  const bool mirrored = m[0][0] * m[1][1] - m[0][1] * m[1][0] < 0;
  for (auto& o : out.outlines) {
    for (auto& v : o.points) {
      const double x = v[0], y = v[1];
      v = {m[0][0] * x + m[0][1] * y + m[0][3], m[1][0] * x + m[1][1] * y + m[1][3]};
    }
    // Keep each outline's orientation consistent with its `positive` flag.
    if (mirrored) std::reverse(o.points.begin(), o.points.end());
  }
  return out;
}

Polygon2 convexHull(const std::vector<const Polygon2*>& polys) {
  std::vector<Vec2> pts;
  for (const Polygon2* p : polys)
    for (const auto& o : p->outlines) pts.insert(pts.end(), o.points.begin(), o.points.end());
  std::sort(pts.begin(), pts.end());
  pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
  Polygon2 out;
  out.sanitized = true;
  if (pts.size() < 3) return out;
  auto cross = [](const Vec2& o, const Vec2& a, const Vec2& b) {
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
  };
  // Andrew's monotone chain; collinear points are dropped.
  std::vector<Vec2> h(2 * pts.size());
  size_t k = 0;
  for (size_t i = 0; i < pts.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], pts[i]) <= 0) --k;
    h[k++] = pts[i];
  }
  for (size_t i = pts.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross(h[k - 2], h[k - 1], pts[i]) <= 0) --k;
    h[k++] = pts[i];
  }
  h.resize(k - 1);
  if (h.size() >= 3) out.outlines.push_back({h, true});
  return out;
}

}  // namespace csg
