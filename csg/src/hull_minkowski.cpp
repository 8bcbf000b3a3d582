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

bool hullOfPoints(std::vector<K::Point_3>& pts, PolyMesh* out) {
  std::sort(pts.begin(), pts.end());
  pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
  if (allCoplanar(pts)) return false;
  HullMesh hm;
  CGAL::convex_hull_3(pts.begin(), pts.end(), hm);
  out->faces.clear();
  for (auto f : hm.faces()) {
    std::vector<Vec3> poly;
    for (auto v : CGAL::vertices_around_face(hm.halfedge(f), hm)) {
      const auto& p = hm.point(v);
      poly.push_back({p.x(), p.y(), p.z()});
    }
    out->faces.push_back(std::move(poly));
  }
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
  if (n.is_convex()) {
    parts.emplace_back();
    addPoints(ev, Geometry::of(s), &parts.back());
    return parts;
  }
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
