// linear_extrude as OpenSCAD 2021.01: slices between z=0 and z=height (or centered), slice k
// rotated by -twist*k/slices degrees and then scaled by 1 + (scale-1)*k/slices; the caps are
// the triangulated shape, each side quad is split along its shorter diagonal.
//
// The slice count without `slices` was measured against openscad 2021.01 (vertex counts of
// twisted / scaled extrusions): a helix length for twist, a planar spiral combined with the
// height for twist with uniform scale (the spiral always shrinking: scale s and 1/s give the
// same count), a straight diagonal for non-uniform scale without twist; twisted counts are
// capped by $fa and floored by ceil(twist/120).
#include <algorithm>
#include <cmath>

#include "twod.h"

namespace csg {

namespace {

constexpr double kGridFine = 0.00000095367431640625;
constexpr double kPi = 3.14159265358979323846;

// A slice count from a real number, clamped so a huge twist cannot overflow an int.
int toCount(double x) {
  if (!(x < kMaxFragments)) return kMaxFragments;
  return std::max(int(std::ceil(x)), 0);
}

int minSlices(double twist) { return std::max(toCount(twist / 120.0), 1); }

int helixSlices(double r, double h, double twist, double fn, double fs, double fa) {
  twist = std::fabs(twist);
  const int lo = minSlices(twist);
  if (r < kGridFine || !std::isfinite(fn)) return lo;
  if (fn > 0) return std::max(toCount(twist / 360.0 * fn), lo);
  const int faSlices = toCount(twist / fa);
  const double arc = r * twist * kPi / 180;
  const int fsSlices = toCount(std::sqrt(h * h + arc * arc) / fs);
  return std::max(std::min(faSlices, fsSlices), lo);
}

int diagonalSlices(double delta, double h, double fn, double fs) {
  if (delta < kGridFine || !std::isfinite(fn)) return 1;
  if (fn > 0) return std::max(toCount(std::floor(fn)), 1);
  return std::max(toCount(std::sqrt(delta * delta + h * h) / fs), 1);
}

// Length of the planar spiral whose radius goes linearly from r0 to r0*s (s <= 1) while it
// turns through `theta` radians: integral of sqrt(r^2 + k^2) dtheta with dr/dtheta = k.
double spiralLength(double r0, double s, double theta) {
  const double r1 = r0 * s;
  if (theta <= 0) return std::fabs(r0 - r1);
  const double k = (r1 - r0) / theta;
  if (std::fabs(k) < 1e-300) return r0 * theta;
  auto F = [k](double u) {
    const double w = std::sqrt(u * u + k * k);
    return 0.5 * (u * w + k * k * std::log(u + w));
  };
  return std::fabs((F(r1) - F(r0)) / k);
}

int conicalSlices(double r, double h, double twist, double scale, double fn, double fs, double fa) {
  twist = std::fabs(twist);
  const int lo = minSlices(twist);
  if (r < kGridFine || !std::isfinite(fn)) return lo;
  if (fn > 0) return std::max(toCount(twist * fn / 360.0), lo);
  const int faSlices = toCount(twist / fa);
  const double s = scale > 1 ? 1 / scale : scale;
  const double p = spiralLength(r, s, twist * kPi / 180);
  const int fsSlices = toCount(std::sqrt(h * h + p * p) / fs);
  return std::max(std::min(faSlices, fsSlices), lo);
}

Vec3 placed(const Vec2& v, double rotDeg, const Vec2& scale, double z) {
  // Rotation by -rot (degree trig: exact at multiples of 30 and 45, as openscad's output
  // shows), then the scale.
  const double c = cosDeg(-rotDeg), s = sinDeg(-rotDeg);
  return {scale[0] * (c * v[0] - s * v[1]), scale[1] * (s * v[0] + c * v[1]), z};
}

double dist2(const Vec3& a, const Vec3& b) {
  return (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
         (a[2] - b[2]) * (a[2] - b[2]);
}

bool sameVec(const Vec3& a, const Vec3& b) { return a[0] == b[0] && a[1] == b[1] && a[2] == b[2]; }

void addTriangle(PolyMesh* m, const Vec3& a, const Vec3& b, const Vec3& c) {
  if (sameVec(a, b) || sameVec(b, c) || sameVec(a, c)) return;
  m->faces.push_back({a, b, c});
}

double signedVolume(const PolyMesh& m) {
  double v = 0;
  for (const auto& f : m.faces) {
    for (size_t i = 1; i + 1 < f.size(); ++i) {
      const Vec3 &a = f[0], &b = f[i], &c = f[i + 1];
      v += a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
           a[2] * (b[0] * c[1] - b[1] * c[0]);
    }
  }
  return v / 6;
}

}  // namespace

/// Flips every face when the mesh came out inside-out (mirroring scales, x < 0 profiles).
void orientOutward(PolyMesh* m) {
  if (signedVolume(*m) >= 0) return;
  for (auto& f : m->faces) std::reverse(f.begin(), f.end());
}

int linearExtrudeSlices(const Polygon2& poly, const LinearExtrudeParams& p) {
  if (p.slices > 0) return p.slices;
  const double fa = std::max(p.fa, 0.01), fs = std::max(p.fs, 0.01);
  const bool uniform = p.scale[0] == p.scale[1];
  double r2 = 0, d2 = 0;
  for (const auto& o : poly.outlines) {
    for (const auto& v : o.points) {
      r2 = std::max(r2, v[0] * v[0] + v[1] * v[1]);
      const double dx = v[0] - v[0] * p.scale[0], dy = v[1] - v[1] * p.scale[1];
      d2 = std::max(d2, dx * dx + dy * dy);
    }
  }
  const double r = std::sqrt(r2), d = std::sqrt(d2);
  if (p.hasTwist) {
    if (p.scale[0] == 1 && p.scale[1] == 1) return helixSlices(r, p.height, p.twist, p.fn, fs, fa);
    // With a twist, a non-uniform scale adds no slices (openscad: twist=10, scale=[3,1]
    // gives one slice).
    if (!uniform) return helixSlices(r, p.height, p.twist, p.fn, fs, fa);
    return conicalSlices(r, p.height, p.twist, p.scale[0], p.fn, fs, fa);
  }
  if (!uniform) return diagonalSlices(d, p.height, p.fn, fs);
  return 1;
}

Polygon2 orientedOutlines(const Polygon2& poly) {
  Polygon2 oriented;
  for (const auto& o : poly.outlines) {
    if (o.points.size() < 3) continue;
    std::vector<Vec2> pts = o.points;
    double a = 0;
    for (size_t i = 0; i < pts.size(); ++i) {
      const Vec2 &u = pts[i], &w = pts[(i + 1) % pts.size()];
      a += u[0] * w[1] - w[0] * u[1];
    }
    if ((a > 0) != o.positive) std::reverse(pts.begin(), pts.end());
    oriented.outlines.push_back({std::move(pts), o.positive});
  }
  return oriented;
}

PolyMesh linearExtrude(const Polygon2& poly, const LinearExtrudeParams& p) {
  PolyMesh mesh;
  const int slices = std::min(linearExtrudeSlices(poly, p), kMaxFragments);
  const double z0 = p.center ? -p.height / 2 : 0;

  const Polygon2 oriented = orientedOutlines(poly);

  auto scaleAt = [&](int k) -> Vec2 {
    const double t = double(k) / slices;
    return {1 + (p.scale[0] - 1) * t, 1 + (p.scale[1] - 1) * t};
  };
  auto rotAt = [&](int k) { return p.twist * k / slices; };
  auto zAt = [&](int k) { return z0 + p.height * k / slices; };

  // Sides.
  for (int k = 0; k < slices; ++k) {
    const double r1 = rotAt(k), r2 = rotAt(k + 1);
    const Vec2 s1 = scaleAt(k), s2 = scaleAt(k + 1);
    const double h1 = zAt(k), h2 = zAt(k + 1);
    const bool splitFirst = sinDeg(r1 - r2) >= 0;
    for (const Outline2& outline : oriented.outlines) {
      const auto& o = outline.points;
      for (size_t i = 0; i < o.size(); ++i) {
        const Vec2 &prev = o[i], &curr = o[(i + 1) % o.size()];
        const Vec3 bp = placed(prev, r1, s1, h1), bc = placed(curr, r1, s1, h1);
        const Vec3 tp = placed(prev, r2, s2, h2), tc = placed(curr, r2, s2, h2);
        // openscad 2021.01's side triangles (read off its STL output) use the shorter
        // diagonal of each quad; on a tie, the twist direction decides.
        const double d1 = dist2(bp, tc), d2 = dist2(bc, tp);
        const bool tie = std::fabs(d1 - d2) <= 1e-12 * (d1 + d2);
        bool useBcTp = tie ? splitFirst != !outline.positive : d2 < d1;
        // Into a top flattened by a zero scale component openscad takes the other diagonal
        // (measured: twist +-90 and -70 with scale [1,0] / [0,2]).
        if (k + 1 == slices && (s2[0] == 0 || s2[1] == 0) && !tie) useBcTp = !useBcTp;
        if (useBcTp) {
          addTriangle(&mesh, bp, bc, tp);
          addTriangle(&mesh, bc, tc, tp);
        } else {
          addTriangle(&mesh, bp, bc, tc);
          addTriangle(&mesh, bp, tc, tp);
        }
      }
    }
  }

  // Caps.
  std::vector<Vec2> verts;
  std::vector<std::array<int, 3>> tris;
  triangulate(oriented, &verts, &tris);
  const Vec2 sTop = scaleAt(slices);
  const bool topCap = sTop[0] != 0 && sTop[1] != 0;
  for (const auto& t : tris) {
    addTriangle(&mesh, placed(verts[t[0]], 0, {1, 1}, zAt(0)),
                placed(verts[t[2]], 0, {1, 1}, zAt(0)), placed(verts[t[1]], 0, {1, 1}, zAt(0)));
    if (topCap) {
      const double r = rotAt(slices), z = zAt(slices);
      addTriangle(&mesh, placed(verts[t[0]], r, sTop, z), placed(verts[t[1]], r, sTop, z),
                  placed(verts[t[2]], r, sTop, z));
    }
  }
  orientOutward(&mesh);
  return mesh;
}

}  // namespace csg
