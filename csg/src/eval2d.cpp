// The 2D half's entry points (geometry.h hooks): node dispatch for the 2D modules and
// extrusions, 2D booleans, hull, minkowski and transforms.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "clipper_ops.h"
#include "twod.h"

namespace csg {

namespace {

std::vector<const Polygon2*> polygonsOf(const std::vector<Geometry>& children) {
  std::vector<const Polygon2*> out;
  for (const auto& g : children)
    if (g.is2D() && g.poly2) out.push_back(g.poly2.get());
  return out;
}

Geometry geometryOf(Polygon2 p) {
  if (p.outlines.empty()) return Geometry::empty();
  return Geometry::of(std::move(p));
}

/// The children of a 2D operation united, as openscad's applyToChildren2D(UNION): one child
/// is taken as it is, several go through Clipper.
Polygon2 unitedChildren(Evaluator& ev, const scad::Node& node) {
  const std::vector<Geometry> children = evaluateChildren(ev, node);
  std::vector<const Polygon2*> polys = polygonsOf(children);
  for (const auto& g : children) {
    if (g.is3D()) {
      warner(ev)("WARNING: Ignoring 3D child object for 2D operation");
      break;
    }
  }
  if (polys.empty()) return Polygon2{{}, true};
  if (polys.size() == 1) return ensureSanitized(*polys[0]);
  return clipperBoolean(BoolOp::Union, polys);
}

// Extrusions whose side walls alone would exceed this many triangles are refused with a
// warning instead of exhausting memory (a typo like twist=1e9 or $fn=1e6 on a big outline).
constexpr double kMaxExtrusionFaces = 2e7;

size_t outlinePoints(const Polygon2& p) {
  size_t n = 0;
  for (const auto& o : p.outlines) n += o.points.size();
  return n;
}

std::string tooManyFaces(const char* what, double faces) {
  char buf[200];
  std::snprintf(buf, sizeof buf,
                "WARNING: %s() would create %.0f faces (more than %.0f); ignoring it", what, faces,
                kMaxExtrusionFaces);
  return buf;
}

double paramOr(const scad::Node& node, const char* key, double fallback) {
  const scad::Param* p = node.param(key);
  return p && p->kind == scad::Param::Kind::Number ? p->number : fallback;
}

bool isTrue(const scad::Node& node, const char* key) {
  const scad::Param* p = node.param(key);
  if (!p) return false;
  switch (p->kind) {
    case scad::Param::Kind::Bool:
      return p->boolean;
    case scad::Param::Kind::Number:
      return p->number != 0;
    case scad::Param::Kind::String:
      return !p->text.empty();
    case scad::Param::Kind::List:
      return !p->list.empty();
    default:
      return false;
  }
}

Geometry evalSquare(const scad::Node& node) {
  double x = 1, y = 1;
  if (const scad::Param* s = node.param("size")) {
    if (s->kind == scad::Param::Kind::Number) {
      x = y = s->number;
    } else if (s->kind == scad::Param::Kind::List && s->list.size() >= 2 &&
               s->list[0].kind == scad::Param::Kind::Number &&
               s->list[1].kind == scad::Param::Kind::Number) {
      x = s->list[0].number;
      y = s->list[1].number;
    }
  }
  return geometryOf(makeSquare(x, y, isTrue(node, "center")));
}

Geometry evalCircle(const scad::Node& node) {
  double fn, fs, fa;
  fragmentParams(node, &fn, &fs, &fa);
  const double r = paramOr(node, "r", 1);
  if (!(r > 0 && std::isfinite(r))) return Geometry::empty();
  return geometryOf(makeCircle(r, fragmentsFromR(r, fn, fs, fa)));
}

Geometry evalOffset(Evaluator& ev, const scad::Node& node) {
  Polygon2 child = unitedChildren(ev, node);
  if (child.outlines.empty()) return Geometry::empty();
  double fn, fs, fa;
  fragmentParams(node, &fn, &fs, &fa);
  // openscad: r wins over delta; no argument at all means r = 1.
  double delta = 1;
  ClipperLib::JoinType join = ClipperLib::jtRound;
  if (const scad::Param* r = node.param("r"); r && r->kind == scad::Param::Kind::Number) {
    delta = r->number;
  } else if (const scad::Param* d = node.param("delta");
             d && d->kind == scad::Param::Kind::Number) {
    delta = d->number;
    join = isTrue(node, "chamfer") ? ClipperLib::jtSquare : ClipperLib::jtMiter;
  }
  const int n = fragmentsFromR(std::fabs(delta), fn, fs, fa);
  const double arcTolerance = std::fabs(delta) * (1 - cosDeg(180.0 / n));
  return geometryOf(offsetPolygon(child, delta, join, 1000000.0, arcTolerance));
}

Geometry evalLinearExtrude(Evaluator& ev, const scad::Node& node) {
  LinearExtrudeParams p;
  fragmentParams(node, &p.fn, &p.fs, &p.fa);
  p.height = paramOr(node, "height", 100);
  p.center = isTrue(node, "center");
  if (const scad::Param* t = node.param("twist"); t && t->kind == scad::Param::Kind::Number) {
    p.twist = t->number;
    p.hasTwist = true;
  }
  if (const scad::Param* s = node.param("slices"); s && s->kind == scad::Param::Kind::Number)
    p.slices = s->number >= 1 && std::isfinite(s->number) ? int(s->number) : 0;
  if (const scad::Param* s = node.param("scale")) {
    if (s->kind == scad::Param::Kind::Number) {
      p.scale = {s->number, s->number};
    } else if (s->kind == scad::Param::Kind::List && s->list.size() >= 2 &&
               s->list[0].kind == scad::Param::Kind::Number &&
               s->list[1].kind == scad::Param::Kind::Number) {
      p.scale = {s->list[0].number, s->list[1].number};
    }
  }
  // openscad extrudes a negative scale component as 0 (towards a point or a line).
  for (double& s : p.scale)
    if (!(s > 0)) s = 0;
  Polygon2 child = unitedChildren(ev, node);
  if (child.outlines.empty() || !(p.height > 0) || !std::isfinite(p.height))
    return Geometry::empty();
  const double faces = 2.0 * linearExtrudeSlices(child, p) * double(outlinePoints(child));
  if (faces > kMaxExtrusionFaces) {
    warner(ev)(tooManyFaces("linear_extrude", faces) + locationSuffix(node.loc));
    return Geometry::empty();
  }
  PolyMesh m = linearExtrude(child, p);
  if (m.faces.empty()) return Geometry::empty();
  return Geometry::of(std::move(m));
}

Geometry evalRotateExtrude(Evaluator& ev, const scad::Node& node) {
  RotateExtrudeParams p;
  fragmentParams(node, &p.fn, &p.fs, &p.fa);
  p.angle = paramOr(node, "angle", 360);
  // openscad turns |angle| >= 360 (and nan) into a full turn.
  if (!(p.angle > -360 && p.angle < 360)) p.angle = 360;
  Polygon2 child = unitedChildren(ev, node);
  if (child.outlines.empty()) return Geometry::empty();
  {
    double fn = p.fn, fs = p.fs, fa = p.fa, maxX = 0;
    for (const auto& o : child.outlines)
      for (const auto& v : o.points) maxX = std::max(maxX, std::fabs(v[0]));
    const double faces = 2.0 * fragmentsFromR(maxX, fn, fs, fa) * double(outlinePoints(child));
    if (faces > kMaxExtrusionFaces) {
      warner(ev)(tooManyFaces("rotate_extrude", faces) + locationSuffix(node.loc));
      return Geometry::empty();
    }
  }
  PolyMesh m;
  std::string error;
  if (!rotateExtrude(child, p, &m, &error)) {
    warner(ev)(error);
    return Geometry::empty();
  }
  if (m.faces.empty()) return Geometry::empty();
  return Geometry::of(std::move(m));
}

Geometry evalProjection(Evaluator& ev, const scad::Node& node) {
  const std::vector<Geometry> children = evaluateChildren(ev, node);
  PolyMesh all;
  for (const auto& g : children) {
    if (!g.is3D()) continue;
    PolyMesh m = meshOf(ev, g);
    all.faces.insert(all.faces.end(), std::make_move_iterator(m.faces.begin()),
                     std::make_move_iterator(m.faces.end()));
  }
  if (all.faces.empty()) return Geometry::empty();
  return geometryOf(projectMesh(all, isTrue(node, "cut")));
}

Geometry evalSurface(Evaluator& ev, const scad::Node& node) {
  const scad::Param* f = node.param("file");
  if (!f || f->kind != scad::Param::Kind::String) return Geometry::empty();
  // A relative name is relative to the folder of the file that called surface(), as for
  // import(); openscad names the file by its absolute path in messages.
  std::string path = resolvePath(ev, node, f->text);
  PolyMesh m;
  std::string error;
  if (!surfaceFromFile(path, isTrue(node, "center"), isTrue(node, "invert"), &m, &error)) {
    warner(ev)("WARNING: " + error + locationSuffix(node.loc));
    return Geometry::empty();
  }
  if (m.faces.empty()) return Geometry::empty();
  return Geometry::of(std::move(m));
}

}  // namespace

// ----- geometry.h hooks -------------------------------------------------------------------

bool is2DNodeName(const std::string& name) {
  static const char* const kNames[] = {"square",     "circle",         "polygon",
                                       "text",       "surface",        "offset",
                                       "projection", "linear_extrude", "rotate_extrude"};
  for (const char* n : kNames)
    if (name == n) return true;
  return false;
}

Geometry transform2D(const Geometry& g, const Mat4& m) {
  if (!g.is2D() || !g.poly2) return g;
  // openscad removes a 2D object scaled by 0 (the caller prints the warning).
  if (m[0][0] * m[1][1] - m[0][1] * m[1][0] == 0) return Geometry::empty();
  return geometryOf(transformPolygon(*g.poly2, m));
}

Geometry evaluate2D(Evaluator& ev, const scad::Node& node) {
  const std::string& n = node.name;
  if (n == "square") return evalSquare(node);
  if (n == "circle") return evalCircle(node);
  if (n == "polygon") return geometryOf(sanitize(makePolygon(node, warner(ev))));
  if (n == "offset") return evalOffset(ev, node);
  if (n == "linear_extrude") return evalLinearExtrude(ev, node);
  if (n == "rotate_extrude") return evalRotateExtrude(ev, node);
  if (n == "projection") return evalProjection(ev, node);
  if (n == "surface") return evalSurface(ev, node);
  warner(ev)("WARNING: " + n + "() is not supported yet, ignoring it" + locationSuffix(node.loc));
  return Geometry::empty();
}

Geometry boolean2D(Evaluator& ev, BoolOp op, const std::vector<Geometry>& children) {
  (void)ev;
  std::vector<const Polygon2*> polys;
  static const Polygon2 kEmpty{{}, true};
  for (size_t i = 0; i < children.size(); ++i) {
    const Geometry& g = children[i];
    if (g.is2D() && g.poly2) {
      polys.push_back(g.poly2.get());
    } else if (g.isEmpty()) {
      // An empty minuend empties a difference, an empty operand an intersection; openscad
      // keeps empty children as empty paths.
      if (op == BoolOp::Intersection || (op == BoolOp::Difference && i == 0))
        return Geometry::empty();
    }
  }
  if (polys.empty()) return Geometry::empty();
  if (polys.size() == 1) return geometryOf(ensureSanitized(*polys[0]));
  return geometryOf(clipperBoolean(op, polys));
}

Geometry resize2D(const scad::Node& node, const Geometry& g) {
  if (!g.is2D() || !g.poly2) return g;
  const BBox2 b = bbox2(*g.poly2);
  if (b.empty) return g;
  double newsize[2] = {0, 0};
  bool autos[2] = {false, false};
  if (const scad::Param* p = node.param("newsize")) {
    if (p->kind == scad::Param::Kind::List) {
      for (size_t i = 0; i < 2 && i < p->list.size(); ++i)
        if (p->list[i].kind == scad::Param::Kind::Number) newsize[i] = p->list[i].number;
    } else if (p->kind == scad::Param::Kind::Number) {
      newsize[0] = newsize[1] = p->number;
    }
  }
  if (const scad::Param* p = node.param("auto")) {
    if (p->kind == scad::Param::Kind::List) {
      for (size_t i = 0; i < 2 && i < p->list.size(); ++i) {
        const scad::Param& q = p->list[i];
        autos[i] = (q.kind == scad::Param::Kind::Bool && q.boolean) ||
                   (q.kind == scad::Param::Kind::Number && q.number != 0);
      }
    } else if (p->kind == scad::Param::Kind::Bool) {
      autos[0] = autos[1] = p->boolean;
    }
  }
  double scale[2] = {1, 1}, autoscale = 0;
  for (int i = 0; i < 2; ++i) {
    const double size = b.max[i] - b.min[i];
    if (newsize[i] > 0 && size > 0) {
      scale[i] = newsize[i] / size;
      autoscale = std::max(autoscale, scale[i]);
    }
  }
  for (int i = 0; i < 2; ++i)
    if (newsize[i] <= 0 && autos[i] && autoscale > 0) scale[i] = autoscale;
  Mat4 m = identity4();
  m[0][0] = scale[0];
  m[1][1] = scale[1];
  return geometryOf(transformPolygon(*g.poly2, m));
}

Geometry hull2D(Evaluator& ev, const std::vector<Geometry>& children) {
  (void)ev;
  return geometryOf(convexHull(polygonsOf(children)));
}

Geometry minkowski2D(Evaluator& ev, const std::vector<Geometry>& children) {
  (void)ev;
  std::vector<const Polygon2*> polys = polygonsOf(children);
  if (polys.empty()) return Geometry::empty();
  return geometryOf(minkowskiPolygons(polys));
}

}  // namespace csg
