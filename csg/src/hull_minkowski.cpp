// hull() and minkowski() in 3D: CGAL convex hulls of point sets; non-convex minkowski
// operands are split with CGAL::convex_decomposition_3 and the pairwise hulls are unioned,
// as OpenSCAD 2021.01 does.
#include "hull_minkowski.h"
// Nef first: convex_decomposition_3.h relies on Nef macros being defined.
#include "nef_types.h"
// clang-format off
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/convex_decomposition_3.h>
#include <CGAL/convex_hull_3.h>

// clang-format on
#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "tessellate.h"

namespace csg {

namespace {
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using HullMesh = CGAL::Surface_mesh<K::Point_3>;

void addPoints(Evaluator& ev, const Geometry& g, std::vector<K::Point_3>* pts) {
  if (g.kind == Geometry::Kind::Mesh3D) {
    for (const auto& f : g.mesh->faces) {
      for (const auto& p : f) pts->emplace_back(p[0], p[1], p[2]);
    }
  } else if (g.kind == Geometry::Kind::Solid3D) {
    const Nef& n = nefOf(g.solid);
    for (auto v = n.vertices_begin(); v != n.vertices_end(); ++v) {
      pts->emplace_back(CGAL::to_double(v->point().x()), CGAL::to_double(v->point().y()),
                        CGAL::to_double(v->point().z()));
    }
  }
  (void)ev;
}

bool allCoplanar(const std::vector<K::Point_3>& pts) {
  if (pts.size() < 4) return true;
  size_t i = 1;
  while (i < pts.size() && pts[i] == pts[0]) ++i;
  if (i == pts.size()) return true;
  size_t j = i + 1;
  while (j < pts.size() && CGAL::collinear(pts[0], pts[i], pts[j])) ++j;
  if (j >= pts.size()) return true;
  for (size_t k = j + 1; k < pts.size(); ++k) {
    if (!CGAL::coplanar(pts[0], pts[i], pts[j], pts[k])) return false;
  }
  return true;
}

/// Converts the triangulated hull to polygons, merging adjacent triangles that lie in one
/// plane up to rounding. Sums of double coordinates (minkowski) put nominally coplanar points
/// a few ulps off their plane; the exact hull then has sliver triangles that collapse when the
/// STL is printed with 6 digits. Merged faces are convex polygons, fanned on export.
void mergeCoplanarFaces(const HullMesh& hm, PolyMesh* out) {
  std::vector<HullMesh::Face_index> faces(hm.faces().begin(), hm.faces().end());
  std::map<HullMesh::Face_index, size_t> id;
  for (size_t i = 0; i < faces.size(); ++i) id[faces[i]] = i;
  std::vector<size_t> parent(faces.size());
  for (size_t i = 0; i < parent.size(); ++i) parent[i] = i;
  auto find = [&](size_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  double scale = 0;
  for (auto v : hm.vertices()) {
    const auto& p = hm.point(v);
    scale = std::max({scale, std::fabs(p.x()), std::fabs(p.y()), std::fabs(p.z())});
  }
  const double tol = 1e-10 * std::max(scale, 1e-30);
  std::vector<K::Vector_3> normal(faces.size());
  std::vector<K::Point_3> anchor(faces.size());
  for (size_t i = 0; i < faces.size(); ++i) {
    auto h = hm.halfedge(faces[i]);
    const auto& a = hm.point(hm.source(h));
    const auto& b = hm.point(hm.target(h));
    const auto& c = hm.point(hm.target(hm.next(h)));
    K::Vector_3 n = CGAL::cross_product(b - a, c - a);
    double len = std::sqrt(CGAL::to_double(n.squared_length()));
    normal[i] = len > 0 ? n / len : n;
    anchor[i] = a;
  }
  for (auto e : hm.edges()) {
    auto h = hm.halfedge(e);
    auto f1 = hm.face(h), f2 = hm.face(hm.opposite(h));
    if (f1 == HullMesh::null_face() || f2 == HullMesh::null_face()) continue;
    size_t i = id[f1], j = id[f2];
    // The far vertex of each triangle must lie on the other's plane.
    const auto& p = hm.point(hm.target(hm.next(h)));
    const auto& q = hm.point(hm.target(hm.next(hm.opposite(h))));
    double dq = std::fabs((q - anchor[i]) * normal[i]);
    double dp = std::fabs((p - anchor[j]) * normal[j]);
    if (dq <= tol && dp <= tol && normal[i] * normal[j] > 0) parent[find(i)] = find(j);
  }
  // Walk each group's boundary: halfedges whose opposite face is in another group.
  std::map<size_t, std::map<HullMesh::Vertex_index, HullMesh::Halfedge_index>> next;
  for (auto h : hm.halfedges()) {
    auto f = hm.face(h);
    if (f == HullMesh::null_face()) continue;
    auto g = hm.face(hm.opposite(h));
    size_t gi = find(id[f]);
    if (g != HullMesh::null_face() && find(id[g]) == gi) continue;
    next[gi][hm.source(h)] = h;
  }
  out->faces.clear();
  for (auto& kv : next) {
    auto& edges = kv.second;
    std::vector<Vec3> poly;
    auto start = edges.begin()->second;
    auto h = start;
    for (size_t guard = 0; guard <= edges.size(); ++guard) {
      const auto& p = hm.point(hm.source(h));
      poly.push_back({p.x(), p.y(), p.z()});
      auto it = edges.find(hm.target(h));
      if (it == edges.end()) break;
      h = it->second;
      if (h == start) break;
    }
    if (poly.size() >= 3) out->faces.push_back(std::move(poly));
  }
}

bool hullOfPoints(std::vector<K::Point_3>& pts, PolyMesh* out) {
  std::sort(pts.begin(), pts.end());
  pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
  if (allCoplanar(pts)) return false;
  HullMesh hm;
  CGAL::convex_hull_3(pts.begin(), pts.end(), hm);
  mergeCoplanarFaces(hm, out);
  out->convex = true;
  return true;
}

/// Convex pieces of a 3D operand as point sets.
std::vector<std::vector<K::Point_3>> convexParts(Evaluator& ev, const Geometry& g) {
  std::vector<std::vector<K::Point_3>> parts;
  if (g.kind == Geometry::Kind::Mesh3D && g.mesh->convex) {
    parts.emplace_back();
    addPoints(ev, g, &parts.back());
    return parts;
  }
  SolidPtr s = g.kind == Geometry::Kind::Solid3D ? g.solid : backend(ev).fromMesh(*g.mesh, nullptr);
  if (!s) {  // not a closed solid: fall back to its hull, as the best available answer
    parts.emplace_back();
    addPoints(ev, g, &parts.back());
    return parts;
  }
  Nef n = nefOf(s);
  CGAL::convex_decomposition_3(n);
  auto vol = n.volumes_begin();
  ++vol;  // outer volume
  for (; vol != n.volumes_end(); ++vol) {
    if (!vol->mark()) continue;
    std::set<Nef::Vertex_const_handle> seen;
    std::vector<K::Point_3> pts;
    // Collect the vertices of the volume's boundary shells.
    for (auto sh = vol->shells_begin(); sh != vol->shells_end(); ++sh) {
      struct Visitor {
        std::vector<K::Point_3>* pts;
        void visit(Nef::Vertex_const_handle v) {
          pts->emplace_back(CGAL::to_double(v->point().x()), CGAL::to_double(v->point().y()),
                            CGAL::to_double(v->point().z()));
        }
        void visit(Nef::Halfedge_const_handle) {}
        void visit(Nef::Halffacet_const_handle) {}
        void visit(Nef::SHalfedge_const_handle) {}
        void visit(Nef::SHalfloop_const_handle) {}
        void visit(Nef::SFace_const_handle) {}
      } visitor{&pts};
      n.visit_shell_objects(Nef::SFace_const_handle(sh), visitor);
    }
    if (!pts.empty()) parts.push_back(std::move(pts));
  }
  return parts;
}
}  // namespace

Geometry hull3D(Evaluator& ev, const std::vector<Geometry>& children) {
  std::vector<K::Point_3> pts;
  for (const auto& g : children) addPoints(ev, g, &pts);
  PolyMesh pm;
  if (!hullOfPoints(pts, &pm)) return Geometry::empty();
  return Geometry::of(std::move(pm));
}

Geometry minkowski3D(Evaluator& ev, const std::vector<Geometry>& children) {
  std::vector<Geometry> ops;
  for (const auto& g : children) {
    if (g.is3D()) ops.push_back(g);
  }
  if (ops.empty()) return Geometry::empty();
  Geometry acc = ops[0];
  for (size_t i = 1; i < ops.size(); ++i) {
    auto pa = convexParts(ev, acc), pb = convexParts(ev, ops[i]);
    std::vector<Geometry> pieces;
    for (const auto& a : pa) {
      for (const auto& b : pb) {
        std::vector<K::Point_3> sum;
        sum.reserve(a.size() * b.size());
        for (const auto& p : a) {
          for (const auto& q : b) sum.emplace_back(p.x() + q.x(), p.y() + q.y(), p.z() + q.z());
        }
        PolyMesh pm;
        if (hullOfPoints(sum, &pm)) pieces.push_back(Geometry::of(std::move(pm)));
      }
    }
    acc = unionAll(ev, pieces);
    if (acc.isEmpty()) return acc;
  }
  return acc;
}

}  // namespace csg
