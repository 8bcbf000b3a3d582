// Clipper-based 2D operations (see clipper_ops.h for the OpenSCAD 2021.01 conventions).
#include "clipper_ops.h"

#include <algorithm>
#include <cmath>

namespace csg {

namespace {

using ClipperLib::cInt;
using ClipperLib::IntPoint;
using ClipperLib::Path;
using ClipperLib::Paths;

// A double -> cInt cast truncates toward zero, which is what OpenSCAD's conversion does.
IntPoint toInt(const Vec2& v) {
  return IntPoint(static_cast<cInt>(v[0] * kClipperScale), static_cast<cInt>(v[1] * kClipperScale));
}

Paths treeToPaths(const ClipperLib::PolyTree& tree) {
  Paths out;
  ClipperLib::PolyTreeToPaths(tree, out);
  return out;
}

}  // namespace

double signedArea(const std::vector<Vec2>& outline) {
  double a = 0;
  const size_t n = outline.size();
  for (size_t i = 0; i < n; ++i) {
    const Vec2& p = outline[i];
    const Vec2& q = outline[(i + 1) % n];
    a += p[0] * q[1] - q[0] * p[1];
  }
  return a / 2;
}

double polygonArea(const Polygon2& poly) {
  double a = 0;
  for (const auto& o : poly.outlines) a += signedArea(o.points);
  return a;
}

ClipperLib::Paths toClipper(const Polygon2& poly) {
  Paths out;
  out.reserve(poly.outlines.size());
  for (const auto& o : poly.outlines) {
    Path p;
    p.reserve(o.points.size());
    for (const auto& v : o.points) p.push_back(toInt(v));
    if (poly.sanitized && ClipperLib::Orientation(p) != o.positive)
      std::reverse(p.begin(), p.end());
    out.push_back(std::move(p));
  }
  return out;
}

Polygon2 fromClipper(const ClipperLib::PolyTree& tree) {
  Polygon2 result;
  result.sanitized = true;
  for (const ClipperLib::PolyNode* node = tree.GetFirst(); node; node = node->GetNext()) {
    Path cleaned;
    ClipperLib::CleanPolygon(node->Contour, cleaned);
    if (cleaned.size() < 3) continue;
    Outline2 o;
    // The hole flag of an offset tree is not reliable; the orientation is.
    o.positive = ClipperLib::Orientation(cleaned);
    o.points.reserve(cleaned.size());
    for (const auto& p : cleaned)
      o.points.push_back({double(p.X) / kClipperScale, double(p.Y) / kClipperScale});
    result.outlines.push_back(std::move(o));
  }
  return result;
}

namespace {

Paths sanitizePaths(const Paths& paths) {
  ClipperLib::Clipper c;
  c.AddPaths(paths, ClipperLib::ptSubject, true);
  ClipperLib::PolyTree tree;
  c.Execute(ClipperLib::ctUnion, tree, ClipperLib::pftEvenOdd, ClipperLib::pftEvenOdd);
  return treeToPaths(tree);
}

Paths sanitizedPaths(const Polygon2& poly) {
  Paths p = toClipper(poly);
  if (!poly.sanitized) p = sanitizePaths(p);
  return p;
}

}  // namespace

Polygon2 sanitize(const Polygon2& poly) {
  ClipperLib::Clipper c;
  c.AddPaths(toClipper(poly), ClipperLib::ptSubject, true);
  ClipperLib::PolyTree tree;
  c.Execute(ClipperLib::ctUnion, tree, ClipperLib::pftEvenOdd, ClipperLib::pftEvenOdd);
  return fromClipper(tree);
}

Polygon2 ensureSanitized(const Polygon2& poly) { return poly.sanitized ? poly : sanitize(poly); }

Polygon2 clipperBoolean(BoolOp op, const std::vector<const Polygon2*>& polys) {
  if (polys.empty()) return Polygon2{{}, true};
  std::vector<Paths> inputs;
  inputs.reserve(polys.size());
  for (const Polygon2* p : polys) inputs.push_back(sanitizedPaths(*p));

  ClipperLib::Clipper c;
  ClipperLib::PolyTree tree;
  if (op == BoolOp::Intersection && inputs.size() >= 2) {
    Paths acc = inputs[0];
    for (size_t i = 1; i < inputs.size(); ++i) {
      c.Clear();
      c.AddPaths(acc, ClipperLib::ptSubject, true);
      c.AddPaths(inputs[i], ClipperLib::ptClip, true);
      c.Execute(ClipperLib::ctIntersection, tree, ClipperLib::pftNonZero, ClipperLib::pftNonZero);
      if (i + 1 < inputs.size()) acc = treeToPaths(tree);
    }
    return fromClipper(tree);
  }
  const ClipperLib::ClipType type = op == BoolOp::Union        ? ClipperLib::ctUnion
                                    : op == BoolOp::Difference ? ClipperLib::ctDifference
                                                               : ClipperLib::ctIntersection;
  for (size_t i = 0; i < inputs.size(); ++i)
    c.AddPaths(inputs[i], i == 0 ? ClipperLib::ptSubject : ClipperLib::ptClip, true);
  c.Execute(type, tree, ClipperLib::pftNonZero, ClipperLib::pftNonZero);
  return fromClipper(tree);
}

Polygon2 offsetPolygon(const Polygon2& poly, double delta, ClipperLib::JoinType join,
                       double miterLimit, double arcTolerance) {
  ClipperLib::ClipperOffset co(miterLimit, arcTolerance * kClipperScale);
  co.AddPaths(sanitizedPaths(poly), join, ClipperLib::etClosedPolygon);
  ClipperLib::PolyTree tree;
  co.Execute(tree, delta * kClipperScale);
  return fromClipper(tree);
}

Polygon2 minkowskiPolygons(const std::vector<const Polygon2*>& polys) {
  if (polys.empty()) return Polygon2{{}, true};
  if (polys.size() == 1) return ensureSanitized(*polys[0]);
  Paths lhs = sanitizedPaths(*polys[0]);
  ClipperLib::PolyTree tree;
  for (size_t k = 1; k < polys.size(); ++k) {
    const Paths rhs = sanitizedPaths(*polys[k]);
    Paths terms;
    for (const Path& a : lhs) {
      for (const Path& b : rhs) {
        Paths sum;
        ClipperLib::MinkowskiSum(a, b, sum, true);
        terms.insert(terms.end(), sum.begin(), sum.end());
      }
    }
    // The swept outlines leave the insides open: add each operand translated by a point of
    // the other, so the union is the filled sum.
    auto addTranslated = [&terms](const Paths& shape, const Paths& by) {
      for (const Path& b : by) {
        if (b.empty() || !ClipperLib::Orientation(b)) continue;
        for (const Path& s : shape) {
          Path t = s;
          for (auto& p : t) p.X += b[0].X, p.Y += b[0].Y;
          terms.push_back(std::move(t));
        }
        break;
      }
    };
    addTranslated(lhs, rhs);
    addTranslated(rhs, lhs);
    ClipperLib::Clipper c;
    c.AddPaths(terms, ClipperLib::ptSubject, true);
    c.Execute(ClipperLib::ctUnion, tree, ClipperLib::pftNonZero, ClipperLib::pftNonZero);
    if (k + 1 < polys.size()) lhs = treeToPaths(tree);
  }
  return fromClipper(tree);
}

Polygon2 unionPathsNonZero(const ClipperLib::Paths& paths, bool strictlySimple) {
  ClipperLib::Clipper c;
  c.StrictlySimple(strictlySimple);
  c.AddPaths(paths, ClipperLib::ptSubject, true);
  ClipperLib::PolyTree tree;
  c.Execute(ClipperLib::ctUnion, tree, ClipperLib::pftNonZero, ClipperLib::pftNonZero);
  return fromClipper(tree);
}

}  // namespace csg
