// The reference csg::Backend: exact booleans with CGAL::Nef_polyhedron_3 over Epeck.
#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polyhedron_3.h>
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
using ExactMesh = CGAL::Polyhedron_3<ExactKernel>;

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

/// Constrained Delaunay triangulation (in doubles, projected along the facet's normal) of a
/// planar facet given as boundary cycles (an outer one and holes), appended to `tris`, each
/// triangle turned to face along `want`. False when the facet is degenerate in doubles (a
/// pinched boundary after rounding); the caller then uses CGAL's exact triangulation.
bool triangulateCycles(const std::vector<DoublePoint>& pts,
                       const std::vector<std::vector<std::size_t>>& cycles,
                       const CGAL::Epick::Vector_3& want,
                       std::vector<std::vector<std::size_t>>* tris) {
  using EK = CGAL::Epick;
  using PT = CGAL::Projection_traits_3<EK>;
  using Vb = CGAL::Triangulation_vertex_base_with_info_2<std::size_t, PT>;
  using Fbi = CGAL::Triangulation_face_base_with_info_2<int, PT>;
  using Fb = CGAL::Constrained_triangulation_face_base_2<PT, Fbi>;
  using TDS = CGAL::Triangulation_data_structure_2<Vb, Fb>;
  using CDT =
      CGAL::Constrained_Delaunay_triangulation_2<PT, TDS, CGAL::No_constraint_intersection_tag>;
  // Corners that round to the same double become one vertex of the exported mesh anyway.
  std::vector<std::vector<std::size_t>> loops;
  size_t total = 0;
  for (const auto& c : cycles) {
    std::vector<std::size_t> pg;
    for (std::size_t k : c) {
      if (pg.empty() || pts[pg.back()] != pts[k]) pg.push_back(k);
    }
    while (pg.size() > 1 && pts[pg.front()] == pts[pg.back()]) pg.pop_back();
    if (pg.size() < 3) continue;  // collapsed to a segment: no area
    total += pg.size();
    loops.push_back(std::move(pg));
  }
  if (loops.empty()) return true;
  if (loops.size() != cycles.size()) return false;  // a hole without its outline
  if (loops.size() == 1 && loops[0].size() == 3) {
    std::vector<std::size_t> t = loops[0];
    const auto &p0 = pts[t[0]], &p1 = pts[t[1]], &p2 = pts[t[2]];
    if (CGAL::cross_product(p1 - p0, p2 - p0) *
            CGAL::Simple_cartesian<double>::Vector_3(want.x(), want.y(), want.z()) <
        0)
      std::swap(t[1], t[2]);
    tris->push_back(std::move(t));
    return true;
  }
  EK::Vector_3 n(0, 0, 0);
  for (const auto& pg : loops) {
    size_t m = pg.size();
    for (size_t i = 0; i < m; ++i) {
      const auto &a = pts[pg[i]], &b = pts[pg[(i + 1) % m]];
      n = n + EK::Vector_3((a.y() - b.y()) * (a.z() + b.z()), (a.z() - b.z()) * (a.x() + b.x()),
                           (a.x() - b.x()) * (a.y() + b.y()));
    }
  }
  if (n == EK::Vector_3(0, 0, 0)) return false;
  size_t before = tris->size();
  bool pinched = false;
  try {
    CDT cdt{PT(n)};
    std::vector<std::vector<CDT::Vertex_handle>> vh(loops.size());
    for (size_t l = 0; l < loops.size(); ++l) {
      for (std::size_t k : loops[l]) {
        size_t known = cdt.number_of_vertices();
        auto v = cdt.insert(EK::Point_3(pts[k].x(), pts[k].y(), pts[k].z()));
        if (cdt.number_of_vertices() == known) {
          // A corner visited twice (a pinched facet, or two corners that round together):
          // one vertex; checked by area below instead of by triangle count.
          pinched = true;
          --total;
        } else {
          v->info() = k + 1;
        }
        vh[l].push_back(v);
      }
    }
    if (cdt.number_of_vertices() != total) return false;
    for (const auto& loop : vh) {
      for (size_t i = 0; i < loop.size(); ++i)
        cdt.insert_constraint(loop[i], loop[(i + 1) % loop.size()]);
    }
    if (cdt.number_of_vertices() != total) return false;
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
    for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
      if (f->info() % 2 == 0) continue;
      std::vector<std::size_t> t{f->vertex(0)->info() - 1, f->vertex(1)->info() - 1,
                                 f->vertex(2)->info() - 1};
      const auto &p0 = pts[t[0]], &p1 = pts[t[1]], &p2 = pts[t[2]];
      EK::Vector_3 tn =
          CGAL::cross_product(EK::Vector_3(p1.x() - p0.x(), p1.y() - p0.y(), p1.z() - p0.z()),
                              EK::Vector_3(p2.x() - p0.x(), p2.y() - p0.y(), p2.z() - p0.z()));
      if (tn * want < 0) std::swap(t[1], t[2]);
      tris->push_back(std::move(t));
    }
  } catch (...) {
    tris->resize(before);
    return false;
  }
  if (pinched) {
    // The triangles must cover the facet's area exactly once (up to rounding).
    auto area = [&](const std::vector<std::size_t>& loop) {
      double a = 0;
      for (size_t i = 0; i < loop.size(); ++i) {
        const auto &p = pts[loop[i]], &q = pts[loop[(i + 1) % loop.size()]];
        EK::Vector_3 c((p.y() - q.y()) * (p.z() + q.z()), (p.z() - q.z()) * (p.x() + q.x()),
                       (p.x() - q.x()) * (p.y() + q.y()));
        a += c * want;
      }
      return a / 2;
    };
    double facet = 0, covered = 0, scale = 0;
    for (const auto& loop : loops) facet += area(loop);
    for (size_t i = before; i < tris->size(); ++i) {
      double a = area((*tris)[i]);
      covered += a;
      scale += std::fabs(a);
    }
    if (!(std::fabs(facet - covered) <= 1e-9 * scale) ||
        !(std::fabs(covered - scale) <= 1e-9 * scale)) {
      tris->resize(before);
      return false;
    }
    return true;
  }
  // A polygon with V corners and H holes has V + 2H - 2 triangles.
  if (tris->size() - before != total + 2 * (loops.size() - 1) - 2) {
    tris->resize(before);
    return false;
  }
  return true;
}

/// The facets of one shell as boundary cycles of vertex indices into `pts`, with the
/// direction each facet must face (CGAL's convention in convert_nef_polyhedron_to_polygon_mesh:
/// a halffacet seen from the shell's volume, its twin's cycles, reversed when unmarked).
struct ShellFacets {
  std::vector<DoublePoint> pts;
  std::vector<std::vector<std::vector<std::size_t>>> facets;
  std::vector<CGAL::Epick::Vector_3> normals;
};

void collectShellFacets(const Nef& nef, Nef::Shell_entry_const_iterator shell, ShellFacets* out) {
  struct Visitor {
    ShellFacets* out;
    std::map<Nef::Vertex_const_handle, std::size_t> index;
    std::size_t id(Nef::Vertex_const_handle v) {
      auto it = index.find(v);
      if (it != index.end()) return it->second;
      out->pts.emplace_back(CGAL::to_double(v->point().x()), CGAL::to_double(v->point().y()),
                            CGAL::to_double(v->point().z()));
      return index.emplace(v, out->pts.size() - 1).first->second;
    }
    void visit(Nef::Halffacet_const_handle opposite) {
      bool marked = opposite->incident_volume()->mark();
      Nef::Halffacet_const_handle f = opposite->twin();
      std::vector<std::vector<std::size_t>> cycles;
      for (auto fc = f->facet_cycles_begin(); fc != f->facet_cycles_end(); ++fc) {
        if (!fc.is_shalfedge()) continue;
        Nef::SHalfedge_const_handle se(fc);
        Nef::SHalfedge_around_facet_const_circulator h(se), end(h);
        std::vector<std::size_t> cycle;
        CGAL_For_all(h, end) cycle.push_back(id(h->source()->center_vertex()));
        if (!marked) std::reverse(cycle.begin(), cycle.end());
        cycles.push_back(std::move(cycle));
      }
      auto v = opposite->plane().orthogonal_vector();
      CGAL::Epick::Vector_3 n(CGAL::to_double(v.x()), CGAL::to_double(v.y()),
                              CGAL::to_double(v.z()));
      out->facets.push_back(std::move(cycles));
      out->normals.push_back(marked ? -n : n);
    }
    void visit(Nef::Vertex_const_handle) {}
    void visit(Nef::Halfedge_const_handle) {}
    void visit(Nef::SHalfedge_const_handle) {}
    void visit(Nef::SHalfloop_const_handle) {}
    void visit(Nef::SFace_const_handle) {}
  } visitor{out, {}};
  nef.visit_shell_objects(Nef::SFace_const_handle(shell), visitor);
}

/// OpenSCAD 2021.01 moves every vertex of a polygon soup onto a grid of 2^-20 units
/// (truncating towards zero) when it turns the soup into a Nef polyhedron; measured: a
/// vertex at x = 129453.9 * 2^-20 comes out at 129453 * 2^-20, at -129453.9 * 2^-20 at
/// -129453 * 2^-20. Doing the same keeps the results alike and the exact numbers short
/// (GMP's multi-limb GCDs were the bulk of the boolean time).
Vec3 snapToGrid(const Vec3& v) {
  Vec3 out;
  for (int i = 0; i < 3; ++i) {
    double scaled = v[i] * kGridScale;
    out[i] = std::fabs(scaled) < 9e15 ? std::trunc(scaled) / kGridScale : v[i];
  }
  return out;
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
    for (const auto& rawFace : mesh.faces) {
      std::vector<Vec3> face = rawFace;
      for (auto& v : face) v = snapToGrid(v);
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
      ShellFacets sf;
      collectShellFacets(nef, shell, &sf);
      pts = std::move(sf.pts);
      bool exact = false;
      for (size_t i = 0; i < sf.facets.size() && !exact; ++i) {
        if (!triangulateCycles(pts, sf.facets[i], sf.normals[i], &polys)) exact = true;
      }
      if (exact) {
        pts.clear();
        polys.clear();
        CGAL::nef_to_pm::collect_polygon_mesh_info(pts, polys, nef, shell, conv, true);
      }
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
