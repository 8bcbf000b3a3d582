// The reference csg::Backend: exact booleans with CGAL::Nef_polyhedron_3 over Epeck.
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/convert_nef_polyhedron_to_polygon_mesh.h>
#include <CGAL/boost/graph/helpers.h>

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
      CGAL::nef_to_pm::collect_polygon_mesh_info(pts, polys, nef, shell, conv, true);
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
