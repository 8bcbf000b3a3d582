// The reference csg::Backend: exact booleans with CGAL::Nef_polyhedron_3 over Epeck.
#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Projection_traits_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <CGAL/boost/graph/convert_nef_polyhedron_to_polygon_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <algorithm>
#include <map>
#include <set>

#include "nef_types.h"
#include "tessellate.h"

namespace csg {

namespace PMP = CGAL::Polygon_mesh_processing;
using ExactPoint = ExactKernel::Point_3;
using ExactMesh = CGAL::Surface_mesh<ExactPoint>;

namespace {

struct DoubleConverter {
  CGAL::Simple_cartesian<double>::Point_3 operator()(const ExactPoint& p) const {
    return {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
  }
};

double signedVolume(const std::vector<Vec3>& v, const std::vector<std::array<int, 3>>& t,
                    size_t from) {
  double vol = 0;
  for (size_t i = from; i < t.size(); ++i) {
    const Vec3 &a = v[t[i][0]], &b = v[t[i][1]], &c = v[t[i][2]];
    vol += a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
           a[2] * (b[0] * c[1] - b[1] * c[0]);
  }
  return vol / 6;
}

using DoublePoint = CGAL::Simple_cartesian<double>::Point_3;

/// Constrained Delaunay triangulation (in doubles, projected along the facet normal) of one
/// simple facet polygon, appended to `tris` with the polygon's orientation. False when the
/// polygon is degenerate in doubles (the caller then uses CGAL's exact triangulation).
bool triangulateFacet(const std::vector<DoublePoint>& pts, const std::vector<std::size_t>& corners,
                      std::vector<std::vector<std::size_t>>* tris) {
  // Corners that round to the same double become one vertex of the exported mesh anyway.
  std::vector<std::size_t> pg;
  for (std::size_t k : corners) {
    if (pg.empty() || pts[pg.back()] != pts[k]) pg.push_back(k);
  }
  while (pg.size() > 1 && pts[pg.front()] == pts[pg.back()]) pg.pop_back();
  if (pg.size() < 3) return true;  // collapsed to a segment: no area to export
  using EK = CGAL::Exact_predicates_inexact_constructions_kernel;
  using PT = CGAL::Projection_traits_3<EK>;
  using Vb = CGAL::Triangulation_vertex_base_with_info_2<std::size_t, PT>;
  using Fbi = CGAL::Triangulation_face_base_with_info_2<int, PT>;
  using Fb = CGAL::Constrained_triangulation_face_base_2<PT, Fbi>;
  using TDS = CGAL::Triangulation_data_structure_2<Vb, Fb>;
  using CDT =
      CGAL::Constrained_Delaunay_triangulation_2<PT, TDS, CGAL::No_constraint_intersection_tag>;
  size_t m = pg.size();
  EK::Vector_3 n(0, 0, 0);
  for (size_t i = 0; i < m; ++i) {
    const auto &a = pts[pg[i]], &b = pts[pg[(i + 1) % m]];
    n = n + EK::Vector_3((a.y() - b.y()) * (a.z() + b.z()), (a.z() - b.z()) * (a.x() + b.x()),
                         (a.x() - b.x()) * (a.y() + b.y()));
  }
  if (n == EK::Vector_3(0, 0, 0)) return false;
  try {
    CDT cdt{PT(n)};
    std::vector<CDT::Vertex_handle> vh;
    for (std::size_t k : pg) {
      auto v = cdt.insert(EK::Point_3(pts[k].x(), pts[k].y(), pts[k].z()));
      if (v->info() != 0 && v->info() != k + 1) return false;  // a pinched polygon
      v->info() = k + 1;
      vh.push_back(v);
    }
    if (cdt.number_of_vertices() != m) return false;
    for (size_t i = 0; i < m; ++i) cdt.insert_constraint(vh[i], vh[(i + 1) % m]);
    if (cdt.number_of_vertices() != m) return false;
    // Inside = odd number of constraint crossings from the infinite face.
    for (auto f = cdt.all_faces_begin(); f != cdt.all_faces_end(); ++f) f->info() = -1;
    std::vector<std::pair<CDT::Face_handle, int>> stack{{cdt.infinite_face(), 0}};
    while (!stack.empty()) {
      auto [f, depth] = stack.back();
      stack.pop_back();
      if (f->info() != -1) continue;
      f->info() = depth;
      for (int i = 0; i < 3; ++i) {
        auto g = f->neighbor(i);
        if (g->info() == -1) stack.push_back({g, cdt.is_constrained({f, i}) ? depth + 1 : depth});
      }
    }
    size_t before = tris->size();
    for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
      if (f->info() % 2 == 0) continue;
      std::vector<std::size_t> t{f->vertex(0)->info() - 1, f->vertex(1)->info() - 1,
                                 f->vertex(2)->info() - 1};
      // Keep the polygon's orientation (its Newell normal `n`).
      const auto &p0 = pts[t[0]], &p1 = pts[t[1]], &p2 = pts[t[2]];
      EK::Vector_3 tn =
          CGAL::cross_product(EK::Vector_3(p1.x() - p0.x(), p1.y() - p0.y(), p1.z() - p0.z()),
                              EK::Vector_3(p2.x() - p0.x(), p2.y() - p0.y(), p2.z() - p0.z()));
      if (tn * n < 0) std::swap(t[1], t[2]);
      tris->push_back(std::move(t));
    }
    if (tris->size() - before != m - 2) {
      tris->resize(before);
      return false;
    }
  } catch (...) {
    return false;
  }
  return true;
}

class NefBackend : public Backend {
 public:
  SolidPtr fromMesh(const PolyMesh& mesh, std::string* error) override {
    std::vector<ExactPoint> points;
    std::vector<std::vector<std::size_t>> polygons;
    std::map<Vec3, std::size_t> index;
    std::vector<std::array<int, 3>> local;
    auto idOf = [&](const Vec3& v) {
      auto it = index.find(v);
      if (it == index.end()) {
        it = index.emplace(v, points.size()).first;
        points.emplace_back(v[0], v[1], v[2]);
      }
      return it->second;
    };
    for (const auto& face : mesh.faces) {
      // Exactly planar polygons go in whole (as openscad builds its Nef polyhedra): every
      // extra triangle edge is work for each later boolean. Others are triangulated.
      if (face.size() > 3) {
        std::vector<std::size_t> poly;
        for (const auto& v : face) {
          std::size_t k = idOf(v);
          if (poly.empty() || poly.back() != k) poly.push_back(k);
        }
        while (poly.size() > 1 && poly.front() == poly.back()) poly.pop_back();
        bool planar = poly.size() >= 3 &&
                      std::set<std::size_t>(poly.begin(), poly.end()).size() == poly.size();
        size_t third = 2;
        while (planar && third < poly.size() &&
               CGAL::collinear(points[poly[0]], points[poly[1]], points[poly[third]]))
          ++third;
        if (third >= poly.size()) planar = false;
        for (size_t k = 2; planar && k < poly.size(); ++k) {
          if (!CGAL::coplanar(points[poly[0]], points[poly[1]], points[poly[third]],
                              points[poly[k]]))
            planar = false;
        }
        // Collinear consecutive corners would make a degenerate Nef facet boundary.
        for (size_t k = 0; planar && k < poly.size(); ++k) {
          if (CGAL::collinear(points[poly[k]], points[poly[(k + 1) % poly.size()]],
                              points[poly[(k + 2) % poly.size()]]))
            planar = false;
        }
        if (planar) {
          polygons.push_back(std::move(poly));
          continue;
        }
      }
      local.clear();
      triangulatePolygon(face, &local);
      for (const auto& t : local) {
        std::vector<std::size_t> tri;
        for (int k : t) {
          auto it = index.find(face[k]);
          if (it == index.end()) {
            it = index.emplace(face[k], points.size()).first;
            points.emplace_back(face[k][0], face[k][1], face[k][2]);
          }
          tri.push_back(it->second);
        }
        if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2]) continue;
        if (CGAL::collinear(points[tri[0]], points[tri[1]], points[tri[2]])) continue;
        polygons.push_back(std::move(tri));
      }
    }
    if (polygons.empty()) return std::make_shared<NefSolid>(Nef());
    if (!PMP::is_polygon_soup_a_polygon_mesh(polygons)) {
      if (error) *error = "the mesh is not a 2-manifold";
      return nullptr;
    }
    ExactMesh sm;
    PMP::polygon_soup_to_polygon_mesh(points, polygons, sm);
    if (!CGAL::is_closed(sm)) {
      if (error) *error = "the mesh is not closed";
      return nullptr;
    }
    return std::make_shared<NefSolid>(Nef(sm));
  }

  SolidPtr apply(BoolOp op, const SolidPtr& a, const SolidPtr& b) override {
    const Nef &na = nefOf(a), &nb = nefOf(b);
    switch (op) {
      case BoolOp::Union:
        return std::make_shared<NefSolid>(na + nb);
      case BoolOp::Difference:
        return std::make_shared<NefSolid>(na - nb);
      case BoolOp::Intersection:
        return std::make_shared<NefSolid>(na * nb);
    }
    return nullptr;
  }

  SolidPtr transform(const SolidPtr& s, const Mat4& m) override {
    Nef n = nefOf(s);
    CGAL::Aff_transformation_3<ExactKernel> t(m[0][0], m[0][1], m[0][2], m[0][3], m[1][0], m[1][1],
                                              m[1][2], m[1][3], m[2][0], m[2][1], m[2][2], m[2][3],
                                              1);
    n.transform(t);
    return std::make_shared<NefSolid>(std::move(n));
  }

  bool isEmpty(const SolidPtr& s) override { return nefOf(s).is_empty(); }

  PolyMesh toMesh(const SolidPtr& s) override {
    std::vector<Vec3> v;
    std::vector<std::array<int, 3>> t;
    nefToTriangles(nefOf(s), &v, &t);
    PolyMesh pm;
    pm.faces.reserve(t.size());
    for (const auto& tri : t) pm.faces.push_back({v[tri[0]], v[tri[1]], v[tri[2]]});
    return pm;
  }

  void toTriangles(const SolidPtr& s, std::vector<Vec3>* vertices,
                   std::vector<std::array<int, 3>>* triangles) override {
    nefToTriangles(nefOf(s), vertices, triangles);
  }

  BBox3 bbox(const SolidPtr& s) override {
    BBox3 b;
    const Nef& n = nefOf(s);
    for (auto v = n.vertices_begin(); v != n.vertices_end(); ++v) {
      b.add({CGAL::to_double(v->point().x()), CGAL::to_double(v->point().y()),
             CGAL::to_double(v->point().z())});
    }
    return b;
  }

  size_t facetCount(const SolidPtr& s) override { return nefOf(s).number_of_facets(); }
};

}  // namespace

void nefToTriangles(const Nef& nef, std::vector<Vec3>* vertices,
                    std::vector<std::array<int, 3>>* triangles) {
  vertices->clear();
  triangles->clear();
  std::map<Vec3, int> index;
  DoubleConverter conv;
  auto vol = nef.volumes_begin();
  if (vol == nef.volumes_end()) return;
  ++vol;  // the unbounded outer volume
  for (; vol != nef.volumes_end(); ++vol) {
    // Each bounded volume contributes the shell that encloses it: for a solid that is its
    // outer surface, for a cavity the cavity's surface seen from inside it (which faces out
    // of the solid); nested shells appear as their own volumes.
    for (auto shell = vol->shells_begin(); shell != vol->shells_end(); ++shell) {
      std::vector<CGAL::Simple_cartesian<double>::Point_3> pts;
      std::vector<std::vector<std::size_t>> polys;
      // Facets without holes come out whole and are triangulated here in doubles (the
      // exported precision; CGAL's exact constrained triangulation cost a fifth of the
      // render on curved models). Facets with holes, and any facet the double triangulation
      // cannot take (pinched after rounding), go through CGAL's exact triangulation.
      CGAL::nef_to_pm::collect_polygon_mesh_info(pts, polys, nef, shell, conv, false);
      std::vector<std::vector<std::size_t>> tris;
      bool exact = false;
      for (const auto& pg : polys) {
        if (pg.size() == 3) {
          tris.push_back(pg);
          continue;
        }
        if (!triangulateFacet(pts, pg, &tris)) {
          exact = true;
          break;
        }
      }
      if (exact) {
        pts.clear();
        tris.clear();
        CGAL::nef_to_pm::collect_polygon_mesh_info(pts, tris, nef, shell, conv, true);
      }
      polys.swap(tris);
      size_t first = triangles->size();
      std::vector<int> remap(pts.size());
      for (size_t i = 0; i < pts.size(); ++i) {
        Vec3 p{pts[i].x(), pts[i].y(), pts[i].z()};
        auto it = index.find(p);
        if (it == index.end()) {
          it = index.emplace(p, static_cast<int>(vertices->size())).first;
          vertices->push_back(p);
        }
        remap[i] = it->second;
      }
      for (const auto& poly : polys) {
        for (size_t k = 1; k + 1 < poly.size(); ++k) {
          std::array<int, 3> t{remap[poly[0]], remap[poly[k]], remap[poly[k + 1]]};
          if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) continue;
          triangles->push_back(t);
        }
      }
      // The shell must add volume when it bounds a marked volume, remove it otherwise.
      double sv = signedVolume(*vertices, *triangles, first);
      bool wantPositive = vol->mark();
      if ((sv < 0) == wantPositive && sv != 0) {
        for (size_t i = first; i < triangles->size(); ++i)
          std::swap((*triangles)[i][1], (*triangles)[i][2]);
      }
      break;  // only the enclosing shell (see above)
    }
  }
}

std::unique_ptr<Backend> makeNefBackend() { return std::make_unique<NefBackend>(); }

}  // namespace csg
