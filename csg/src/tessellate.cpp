// Tessellation of the 3D primitives exactly as OpenSCAD 2021.01 places their vertices, the
// fragment rule, degree trigonometry, and the planar-polygon triangulation used on export.
#include "tessellate.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace csg {

namespace {
// OpenSCAD's grid: radii below 2^-20 give the minimum fragment count.
constexpr double kGridFine = 0.00000095367431640625;
constexpr double kPi = 3.14159265358979323846;
}  // namespace

void BBox3::add(const Vec3& p) {
  if (empty) {
    min = max = p;
    empty = false;
    return;
  }
  for (int i = 0; i < 3; ++i) {
    min[i] = std::min(min[i], p[i]);
    max[i] = std::max(max[i], p[i]);
  }
}

bool BBox3::overlaps(const BBox3& o) const {
  if (empty || o.empty) return false;
  for (int i = 0; i < 3; ++i) {
    if (max[i] < o.min[i] || o.max[i] < min[i]) return false;
  }
  return true;
}

int fragmentsFromR(double r, double fn, double fs, double fa) {
  if (!(r >= kGridFine)) return 3;  // also NaN
  if (fn > 0) {
    if (!std::isfinite(fn) || fn > kMaxFragments) return kMaxFragments;
    return std::max(static_cast<int>(fn), 3);
  }
  fs = std::max(fs, 0.01);
  fa = std::max(fa, 0.01);
  double n = std::ceil(std::max(std::min(360.0 / fa, r * 2 * kPi / fs), 5.0));
  if (!std::isfinite(n) || n > kMaxFragments) return kMaxFragments;
  return static_cast<int>(n);
}

namespace {

// sin at 0, 30, 45, 60 and 90 degrees.
const double kExactSin[] = {0.0, 0.5, std::sqrt(0.5), std::sqrt(3.0) / 2.0, 1.0};

// sin (cosine false) or cos (cosine true) of a finite x in degrees: folded into [0, 90] by the
// symmetries of the function, exact at 0, 30, 45, 60 and 90 there.
double degreeTrig(double x, bool cosine) {
  x = std::fmod(x, 360.0);
  if (x < 0) x += 360.0;
  bool negate = false;
  if (x >= 180.0) {
    x -= 180.0;
    negate = true;
  }
  if (x > 90.0) {
    x = 180.0 - x;
    if (cosine) negate = !negate;
  }
  const int exact = x == 0.0    ? 0
                    : x == 30.0 ? 1
                    : x == 45.0 ? 2
                    : x == 60.0 ? 3
                    : x == 90.0 ? 4
                                : -1;
  double v;
  if (exact >= 0) {
    v = kExactSin[cosine ? 4 - exact : exact];
  } else if (x < 45.0) {
    v = cosine ? std::cos(x * kPi / 180.0) : std::sin(x * kPi / 180.0);
  } else {
    const double y = (90.0 - x) * kPi / 180.0;
    v = cosine ? std::sin(y) : std::cos(y);
  }
  return negate ? -v : v;
}

}  // namespace

double sinDeg(double x) { return std::isfinite(x) ? degreeTrig(x, false) : std::sin(x); }

double cosDeg(double x) { return std::isfinite(x) ? degreeTrig(x, true) : std::cos(x); }

double paramNumber(const scad::Node& node, const std::string& key, double fallback) {
  const scad::Param* p = node.param(key);
  if (!p || p->kind != scad::Param::Kind::Number) return fallback;
  return p->number;
}

bool paramBool(const scad::Node& node, const std::string& key, bool fallback) {
  const scad::Param* p = node.param(key);
  if (!p) return fallback;
  if (p->kind == scad::Param::Kind::Bool) return p->boolean;
  if (p->kind == scad::Param::Kind::Number) return p->number != 0;
  return fallback;
}

void fragmentParams(const scad::Node& node, double* fn, double* fs, double* fa) {
  *fn = paramNumber(node, "$fn", 0);
  *fs = paramNumber(node, "$fs", 2);
  *fa = paramNumber(node, "$fa", 12);
}

Vec3 apply(const Mat4& m, const Vec3& p) {
  Vec3 r;
  for (int i = 0; i < 3; ++i) r[i] = m[i][0] * p[0] + m[i][1] * p[1] + m[i][2] * p[2] + m[i][3];
  return r;
}

Mat4 identity4() {
  Mat4 m{};
  for (int i = 0; i < 4; ++i) m[i][i] = 1;
  return m;
}

bool matrixOf(const scad::Node& node, Mat4* m) {
  const scad::Param* p = nullptr;
  for (const auto& kv : node.params) {
    if (kv.second.kind == scad::Param::Kind::List) {
      p = &kv.second;
      break;
    }
  }
  if (!p || p->list.size() < 3) return false;
  *m = identity4();
  for (size_t i = 0; i < std::min<size_t>(4, p->list.size()); ++i) {
    const scad::Param& row = p->list[i];
    if (row.kind != scad::Param::Kind::List || row.list.size() < 4) return false;
    for (size_t j = 0; j < 4; ++j) {
      if (row.list[j].kind != scad::Param::Kind::Number) return false;
      (*m)[i][j] = row.list[j].number;
    }
  }
  return true;
}

double determinant3(const Mat4& m) {
  return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
         m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
         m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
}

namespace {
bool vec3Param(const scad::Param* p, Vec3* out) {
  if (!p) return false;
  if (p->kind == scad::Param::Kind::Number) {
    *out = {p->number, p->number, p->number};
    return true;
  }
  if (p->kind != scad::Param::Kind::List || p->list.size() != 3) return false;
  for (int i = 0; i < 3; ++i) {
    if (p->list[i].kind != scad::Param::Kind::Number) return false;
    (*out)[i] = p->list[i].number;
  }
  return true;
}

std::vector<Vec2> circlePoints(double r, int n) {
  std::vector<Vec2> pts(n);
  for (int i = 0; i < n; ++i) {
    double phi = 360.0 * i / n;
    pts[i] = {r * cosDeg(phi), r * sinDeg(phi)};
  }
  return pts;
}

bool tooBig(const std::string& what, double vertices, const Warn& warn) {
  if (vertices <= kMaxPrimitiveVertices) return false;
  warn("ERROR: " + what + " would need " + std::to_string(static_cast<long long>(vertices)) +
       " vertices, more than the limit of " + std::to_string(kMaxPrimitiveVertices) +
       " (reduce $fn, or raise $fa/$fs)");
  return true;
}
}  // namespace

int cappedFragments(const scad::Node& node, double r, const Warn& warn) {
  double fn, fs, fa;
  fragmentParams(node, &fn, &fs, &fa);
  int n = fragmentsFromR(r, fn, fs, fa);
  if (n < kMaxFragments || !(r >= kGridFine)) return n;
  std::ostringstream why;
  if (fn > 0) {
    why << "$fn = " << fn;
  } else {
    double raw = std::ceil(
        std::max(std::min(360.0 / std::max(fa, 0.01), r * 2 * kPi / std::max(fs, 0.01)), 5.0));
    if (raw <= kMaxFragments) return n;
    why << "$fa = " << fa << ", $fs = " << fs << " with r = " << r;
  }
  if (fn > 0 && fn <= kMaxFragments) return n;
  warn("WARNING: " + why.str() + " asks for more than " + std::to_string(kMaxFragments) +
       " fragments; capped at " + std::to_string(kMaxFragments) + locationSuffix(node));
  return n;
}

bool makeCube(const scad::Node& node, PolyMesh* out) {
  Vec3 size{1, 1, 1};
  vec3Param(node.param("size"), &size);
  bool center = paramBool(node, "center", false);
  for (double s : size) {
    if (!(s > 0) || !std::isfinite(s)) return false;
  }
  Vec3 lo{0, 0, 0}, hi = size;
  if (center) {
    for (int i = 0; i < 3; ++i) {
      lo[i] = -size[i] / 2;
      hi[i] = size[i] / 2;
    }
  }
  auto P = [&](int x, int y, int z) {
    return Vec3{x ? hi[0] : lo[0], y ? hi[1] : lo[1], z ? hi[2] : lo[2]};
  };
  out->faces = {
      {P(0, 0, 1), P(1, 0, 1), P(1, 1, 1), P(0, 1, 1)},  // top
      {P(0, 1, 0), P(1, 1, 0), P(1, 0, 0), P(0, 0, 0)},  // bottom
      {P(0, 0, 0), P(1, 0, 0), P(1, 0, 1), P(0, 0, 1)},  // front (y = lo)
      {P(1, 0, 0), P(1, 1, 0), P(1, 1, 1), P(1, 0, 1)},  // right
      {P(1, 1, 0), P(0, 1, 0), P(0, 1, 1), P(1, 1, 1)},  // back
      {P(0, 1, 0), P(0, 0, 0), P(0, 0, 1), P(0, 1, 1)},  // left
  };
  out->convex = true;
  return true;
}

bool makeSphere(const scad::Node& node, const Warn& warn, PolyMesh* out, bool* failed) {
  *failed = false;
  double r = paramNumber(node, "r", 1);
  if (!(r > 0) || !std::isfinite(r)) return false;
  int fragments = cappedFragments(node, r, warn);
  int rings = (fragments + 1) / 2;
  if (tooBig("sphere()", double(rings) * fragments, warn)) {
    *failed = true;
    return false;
  }
  std::vector<std::vector<Vec3>> ring(rings);
  for (int i = 0; i < rings; ++i) {
    double phi = 180.0 * (i + 0.5) / rings;
    double rr = r * sinDeg(phi), z = r * cosDeg(phi);
    for (const Vec2& p : circlePoints(rr, fragments)) ring[i].push_back({p[0], p[1], z});
  }
  out->faces.clear();
  out->faces.push_back(ring[0]);  // top cap, counter-clockwise from above
  for (int i = 0; i + 1 < rings; ++i) {
    const auto& a = ring[i];
    const auto& b = ring[i + 1];
    for (int j = 0; j < fragments; ++j) {
      int k = (j + 1) % fragments;
      out->faces.push_back({a[j], b[j], b[k], a[k]});
    }
  }
  std::vector<Vec3> bottom(ring[rings - 1].rbegin(), ring[rings - 1].rend());
  out->faces.push_back(bottom);
  out->convex = true;
  return true;
}

bool makeCylinder(const scad::Node& node, const Warn& warn, PolyMesh* out, bool* failed) {
  *failed = false;
  double h = paramNumber(node, "h", 1);
  double r1 = paramNumber(node, "r1", 1), r2 = paramNumber(node, "r2", 1);
  bool center = paramBool(node, "center", false);
  if (!(h > 0) || !std::isfinite(h) || !(r1 >= 0) || !(r2 >= 0) || !std::isfinite(r1) ||
      !std::isfinite(r2) || (r1 <= 0 && r2 <= 0)) {
    return false;
  }
  int n = cappedFragments(node, std::max(r1, r2), warn);
  if (tooBig("cylinder()", 2.0 * n, warn)) {
    *failed = true;
    return false;
  }
  double z1 = center ? -h / 2 : 0, z2 = center ? h / 2 : h;
  auto c1 = circlePoints(r1, n), c2 = circlePoints(r2, n);
  auto P1 = [&](int i) { return Vec3{c1[i][0], c1[i][1], z1}; };
  auto P2 = [&](int i) { return Vec3{c2[i][0], c2[i][1], z2}; };
  out->faces.clear();
  for (int i = 0; i < n; ++i) {
    int j = (i + 1) % n;
    if (r1 == r2) {
      out->faces.push_back({P1(i), P1(j), P2(j), P2(i)});
    } else {
      if (r1 > 0) out->faces.push_back({P1(i), P1(j), P2(i)});
      if (r2 > 0) out->faces.push_back({P2(i), P1(j), P2(j)});
    }
  }
  if (r1 > 0) {
    std::vector<Vec3> bottom;
    for (int i = n - 1; i >= 0; --i) bottom.push_back(P1(i));
    out->faces.push_back(bottom);
  }
  if (r2 > 0) {
    std::vector<Vec3> top;
    for (int i = 0; i < n; ++i) top.push_back(P2(i));
    out->faces.push_back(top);
  }
  out->convex = true;
  return true;
}

std::string locationSuffix(const scad::Node& node) {
  if (!node.loc.file || node.loc.file->empty()) return "";
  std::string f = *node.loc.file;
  size_t slash = f.find_last_of('/');
  if (slash != std::string::npos) f = f.substr(slash + 1);
  return " in file " + f + ", line " + std::to_string(node.loc.firstLine);
}

bool makePolyhedron(const scad::Node& node, const Warn& warn, PolyMesh* out) {
  std::vector<Vec3> points;
  const scad::Param* pp = node.param("points");
  if (pp && pp->kind == scad::Param::Kind::List) {
    for (const auto& q : pp->list) {
      Vec3 v{0, 0, 0};
      if (q.kind == scad::Param::Kind::List && q.list.size() >= 3) {
        for (int i = 0; i < 3; ++i) {
          if (q.list[i].kind == scad::Param::Kind::Number) v[i] = q.list[i].number;
        }
      }
      points.push_back(v);
    }
  }
  const scad::Param* fp = node.param("faces");
  if (!fp) fp = node.param("triangles");
  out->faces.clear();
  bool degenerate = false;
  if (fp && fp->kind == scad::Param::Kind::List) {
    for (size_t fi = 0; fi < fp->list.size(); ++fi) {
      const auto& face = fp->list[fi];
      if (face.kind != scad::Param::Kind::List) continue;
      std::vector<Vec3> poly;
      for (size_t k = 0; k < face.list.size(); ++k) {
        const auto& idx = face.list[k];
        double d = idx.kind == scad::Param::Kind::Number ? idx.number : -1;
        if (d >= 0 && d < static_cast<double>(points.size()) && d == std::floor(d)) {
          poly.push_back(points[static_cast<size_t>(d)]);
        } else {
          std::string shown = idx.kind == scad::Param::Kind::Number
                                  ? std::to_string(static_cast<long long>(d))
                                  : std::string("undef");
          warn("WARNING: Point index " + shown + " is out of bounds (from faces[" +
               std::to_string(fi) + "][" + std::to_string(k) + "])" + locationSuffix(node));
        }
      }
      if (poly.size() < 3) {
        degenerate = true;
        continue;
      }
      // OpenSCAD's faces are clockwise seen from outside; ours are counter-clockwise.
      std::reverse(poly.begin(), poly.end());
      out->faces.push_back(std::move(poly));
    }
  }
  if (degenerate) warn("WARNING: PolySet has degenerate polygons");
  out->convex = false;
  return !out->faces.empty();
}

// ----- planar polygon triangulation (ear clipping in the dominant projection plane) -------

Vec3 newellNormal(const std::vector<Vec3>& poly) {
  Vec3 n{0, 0, 0};
  for (size_t i = 0; i < poly.size(); ++i) {
    const Vec3& a = poly[i];
    const Vec3& b = poly[(i + 1) % poly.size()];
    n[0] += (a[1] - b[1]) * (a[2] + b[2]);
    n[1] += (a[2] - b[2]) * (a[0] + b[0]);
    n[2] += (a[0] - b[0]) * (a[1] + b[1]);
  }
  return n;
}

namespace {
double cross2(const Vec2& o, const Vec2& a, const Vec2& b) {
  return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
}
}  // namespace

void triangulatePolygon(const std::vector<Vec3>& poly, std::vector<std::array<int, 3>>* tris) {
  size_t n = poly.size();
  if (n < 3) return;
  if (n == 3) {
    tris->push_back({0, 1, 2});
    return;
  }
  Vec3 nrm = newellNormal(poly);
  int axis = 0;
  for (int i = 1; i < 3; ++i) {
    if (std::fabs(nrm[i]) > std::fabs(nrm[axis])) axis = i;
  }
  int u = (axis + 1) % 3, v = (axis + 2) % 3;
  bool flip = nrm[axis] < 0;
  std::vector<Vec2> p(n);
  for (size_t i = 0; i < n; ++i) p[i] = {poly[i][u], flip ? -poly[i][v] : poly[i][v]};
  std::vector<int> idx(n);
  for (size_t i = 0; i < n; ++i) idx[i] = static_cast<int>(i);
  // Corners whose turn is below `eps` count as straight: sums of doubles (minkowski, hulls)
  // leave nominally collinear points a few ulps off their line, and a triangle through
  // them would print as a degenerate facet.
  double extent = 0;
  for (const Vec2& q : p)
    extent = std::max({extent, std::fabs(q[0] - p[0][0]), std::fabs(q[1] - p[0][1])});
  const double eps = 1e-12 * extent * extent;
  // Strictly convex polygons (every primitive face) take the fan directly.
  bool convex = true;
  for (size_t i = 0; i < n && convex; ++i) {
    if (cross2(p[i], p[(i + 1) % n], p[(i + 2) % n]) <= eps) convex = false;
  }
  if (convex) {
    for (size_t i = 1; i + 1 < n; ++i) tris->push_back({0, int(i), int(i + 1)});
    return;
  }
  size_t guard = 0;
  while (idx.size() > 3 && guard < n * n) {
    ++guard;
    bool clipped = false;
    size_t m = idx.size();
    for (size_t i = 0; i < m; ++i) {
      int a = idx[(i + m - 1) % m], b = idx[i], c = idx[(i + 1) % m];
      if (cross2(p[a], p[b], p[c]) <= eps) continue;
      bool inside = false;
      for (size_t k = 0; k < m && !inside; ++k) {
        int q = idx[k];
        if (q == a || q == b || q == c) continue;
        if (cross2(p[a], p[b], p[q]) >= -eps && cross2(p[b], p[c], p[q]) >= -eps &&
            cross2(p[c], p[a], p[q]) >= -eps)
          inside = true;
      }
      if (inside) continue;
      tris->push_back({a, b, c});
      idx.erase(idx.begin() + static_cast<long>(i));
      clipped = true;
      break;
    }
    if (!clipped) break;  // degenerate: fan the rest
  }
  for (size_t i = 1; i + 1 < idx.size(); ++i) tris->push_back({idx[0], idx[i], idx[i + 1]});
}

void polyMeshToMesh(const PolyMesh& pm, Mesh* out) {
  out->vertices.clear();
  out->triangles.clear();
  std::map<Vec3, int> index;
  auto id = [&](const Vec3& p) {
    auto it = index.find(p);
    if (it != index.end()) return it->second;
    int k = static_cast<int>(out->vertices.size());
    out->vertices.push_back(p);
    index.emplace(p, k);
    return k;
  };
  std::vector<std::array<int, 3>> local;
  for (const auto& f : pm.faces) {
    local.clear();
    triangulatePolygon(f, &local);
    for (const auto& t : local) {
      int a = id(f[t[0]]), b = id(f[t[1]]), c = id(f[t[2]]);
      if (a == b || b == c || a == c) continue;
      out->triangles.push_back({a, b, c});
    }
  }
}

BBox3 bboxOf(const PolyMesh& pm) {
  BBox3 b;
  for (const auto& f : pm.faces) {
    for (const auto& p : f) b.add(p);
  }
  return b;
}

}  // namespace csg
