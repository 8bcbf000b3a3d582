// Cap triangulation: a constrained Delaunay triangulation (CGAL, exact predicates) of all
// outline edges, keeping the faces at odd nesting depth. It adds no points, so a polygon with
// n vertices and h holes gives n + 2h - 2 triangles, the same counts as openscad's caps.
// CGAL stays in this one file because it is slow to compile.
#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <deque>

#include "twod.h"

namespace csg {

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
struct FaceInfo {
  int nesting = -1;
};
using Vb = CGAL::Triangulation_vertex_base_with_info_2<int, K>;
using Fbi = CGAL::Triangulation_face_base_with_info_2<FaceInfo, K>;
using Fb = CGAL::Constrained_triangulation_face_base_2<K, Fbi>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using CDT = CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::Exact_predicates_tag>;

// Flood fill from the infinite face: crossing a constrained edge adds one nesting level.
void markNesting(CDT& cdt) {
  for (auto f = cdt.all_faces_begin(); f != cdt.all_faces_end(); ++f) f->info().nesting = -1;
  std::deque<std::pair<CDT::Face_handle, int>> border{{cdt.infinite_face(), 0}};
  while (!border.empty()) {
    auto [start, level] = border.front();
    border.pop_front();
    if (start->info().nesting != -1) continue;
    std::deque<CDT::Face_handle> queue{start};
    while (!queue.empty()) {
      CDT::Face_handle f = queue.front();
      queue.pop_front();
      if (f->info().nesting != -1) continue;
      f->info().nesting = level;
      for (int i = 0; i < 3; ++i) {
        CDT::Face_handle n = f->neighbor(i);
        if (n->info().nesting != -1) continue;
        if (cdt.is_constrained(CDT::Edge(f, i)))
          border.push_back({n, level + 1});
        else
          queue.push_back(n);
      }
    }
  }
}

}  // namespace

bool triangulate(const Polygon2& poly, std::vector<Vec2>* vertices,
                 std::vector<std::array<int, 3>>* triangles) {
  vertices->clear();
  triangles->clear();
  try {
    CDT cdt;
    for (const auto& o : poly.outlines) {
      if (o.points.size() < 3) continue;
      std::vector<CDT::Vertex_handle> handles;
      handles.reserve(o.points.size());
      for (const auto& p : o.points) {
        CDT::Vertex_handle v = cdt.insert(K::Point_2(p[0], p[1]));
        if (v->info() < 0 || v->info() >= int(vertices->size()) || (*vertices)[v->info()] != p) {
          v->info() = int(vertices->size());
        }
        if (v->info() == int(vertices->size())) vertices->push_back(p);
        handles.push_back(v);
      }
      for (size_t i = 0; i < handles.size(); ++i) {
        CDT::Vertex_handle a = handles[i], b = handles[(i + 1) % handles.size()];
        if (a != b) cdt.insert_constraint(a, b);
      }
    }
    markNesting(cdt);
    for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
      if (f->info().nesting % 2 != 1) continue;
      triangles->push_back({f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info()});
    }
  } catch (const std::exception&) {
    return false;
  }
  return true;
}

}  // namespace csg
