// Everything in deform that needs CGAL, kept in this one file (CGAL headers are slow to
// compile): the self-intersection test, edge-collapse simplification and the exact
// inside/outside test used by voxelization. No CGAL type leaves this file.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/repair_degeneracies.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Polygon_mesh_processing/shape_predicates.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Bounded_normal_change_filter.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Count_stop_predicate.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/LindstromTurk_cost.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/LindstromTurk_placement.h>
#include <CGAL/Surface_mesh_simplification/edge_collapse.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <sstream>

#include "deform/deform.h"

namespace deform {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
namespace PMP = CGAL::Polygon_mesh_processing;
namespace SMS = CGAL::Surface_mesh_simplification;

// S must be closed and manifold (checkClosedManifold) so every add_face succeeds.
bool toMesh(const TriSurface& S, Mesh& m, std::string& error) {
  std::vector<Mesh::Vertex_index> v(S.V.rows());
  for (int i = 0; i < S.V.rows(); ++i) v[i] = m.add_vertex(Point(S.V(i, 0), S.V(i, 1), S.V(i, 2)));
  for (int f = 0; f < S.F.rows(); ++f)
    if (m.add_face(v[S.F(f, 0)], v[S.F(f, 1)], v[S.F(f, 2)]) == Mesh::null_face()) {
      error = "surface is not manifold (triangle " + std::to_string(f) + " cannot be added)";
      return false;
    }
  return true;
}

TriSurface fromMesh(const Mesh& m) {
  TriSurface S;
  S.V.resize(m.number_of_vertices(), 3);
  std::vector<int> index(m.num_vertices(), -1);
  int n = 0;
  for (Mesh::Vertex_index v : m.vertices()) {
    const Point& p = m.point(v);
    S.V.row(n) = Eigen::RowVector3d(p.x(), p.y(), p.z());
    index[v.idx()] = n++;
  }
  S.F.resize(m.number_of_faces(), 3);
  int f = 0;
  for (Mesh::Face_index fi : m.faces()) {
    int c = 0;
    for (Mesh::Vertex_index v : CGAL::vertices_around_face(m.halfedge(fi), m))
      S.F(f, c++) = index[v.idx()];
    ++f;
  }
  return S;
}

std::string faceText(const TriSurface& S, int f) {
  std::ostringstream s;
  s << "triangle " << f << " [";
  for (int c = 0; c < 3; ++c)
    s << (c ? ", " : "") << "(" << S.V(S.F(f, c), 0) << ", " << S.V(S.F(f, c), 1) << ", "
      << S.V(S.F(f, c), 2) << ")";
  return s.str() + "]";
}

}  // namespace

bool checkNoSelfIntersection(const TriSurface& S, std::string& error) {
  try {
    Mesh m;
    if (!toMesh(S, m, error)) return false;
    std::vector<std::pair<Mesh::Face_index, Mesh::Face_index>> pairs;
    PMP::self_intersections(m, std::back_inserter(pairs));
    if (!pairs.empty()) {
      error = "surface intersects itself: " + faceText(S, int(pairs[0].first.idx())) + " crosses " +
              faceText(S, int(pairs[0].second.idx())) + " (" + std::to_string(pairs.size()) +
              " intersecting pair(s))";
      return false;
    }
    return true;
  } catch (const std::exception& e) {
    error = std::string("self-intersection test failed: ") + e.what();
    return false;
  }
}

bool repairDegenerateFaces(const TriSurface& S, TriSurface& out, int& removed, std::string& error) {
  removed = 0;
  try {
    Mesh m;
    if (!toMesh(S, m, error)) return false;
    for (Mesh::Face_index f : m.faces()) removed += PMP::is_degenerate_triangle_face(f, m);
    if (removed == 0) {
      out = S;
      return true;
    }
    if (!PMP::remove_degenerate_faces(m)) {
      error = "surface has " + std::to_string(removed) +
              " degenerate (zero-area) triangles that could not be removed";
      return false;
    }
    // No collect_garbage: iterating the live elements keeps the surviving vertices in order.
    out = fromMesh(m);
    return true;
  } catch (const std::exception& e) {
    error = std::string("degenerate-triangle repair failed: ") + e.what();
    return false;
  }
}

std::vector<int> classifyPoints(const TriSurface& S, const Eigen::MatrixXd& P) {
  std::vector<int> side(P.rows(), -1);
  Mesh m;
  std::string error;
  if (P.rows() == 0 || !toMesh(S, m, error)) return side;
  CGAL::Side_of_triangle_mesh<Mesh, K> inside(m);
  for (int i = 0; i < P.rows(); ++i) {
    CGAL::Bounded_side b = inside(Point(P(i, 0), P(i, 1), P(i, 2)));
    side[i] = b == CGAL::ON_BOUNDED_SIDE ? 1 : b == CGAL::ON_BOUNDARY ? 0 : -1;
  }
  return side;
}

namespace {
const double kShapeWeight = 0.5;  // Lindstrom-Turk shape term (volume and boundary: 0.5 each)
}  // namespace

bool simplifySurface(const TriSurface& S, int maxFaces, TriSurface& out, std::string& error) {
  if (maxFaces < 4) {
    error = "cannot simplify to fewer than 4 triangles";
    return false;
  }
  try {
    Mesh m;
    if (!toMesh(S, m, error)) return false;
    // A closed mesh has E = 3F/2: stopping below 3*maxFaces/2 edges leaves fewer than maxFaces.
    SMS::Count_stop_predicate<Mesh> stop(size_t(maxFaces) * 3 / 2);
    // Lindstrom-Turk with a shape term: the default (volume and boundary only) leaves needle
    // and cap triangles (angles down to 0.2 degrees on bunny), whose sliver tets give the
    // cotangent Laplacian entries in the thousands and the bilaplacian a conditioning that
    // makes bounded biharmonic weights numerically non-unique. No collapse may flip a normal.
    const SMS::internal::LindstromTurk_params lt(0.5, 0.5, kShapeWeight);
    SMS::edge_collapse(m, stop,
                       CGAL::parameters::get_cost(SMS::LindstromTurk_cost<Mesh>(lt))
                           .get_placement(SMS::LindstromTurk_placement<Mesh>(lt))
                           .filter(SMS::Bounded_normal_change_filter<>()));
    m.collect_garbage();
    // Then caps (an angle over 160 degrees: flip the long edge) and needles (longest over
    // shortest edge above 8: collapse the short edge, if shorter than half the mean edge),
    // from the collapse or already in the input (bunny.stl has angles of 0.15 degrees). Kept
    // only if the result is still a closed surface without self-intersections.
    {
      Mesh cleaned = m;
      double mean = 0;
      for (Mesh::Edge_index e : cleaned.edges())
        mean += std::sqrt(CGAL::squared_distance(cleaned.point(cleaned.vertex(e, 0)),
                                                 cleaned.point(cleaned.vertex(e, 1))));
      mean /= std::max<double>(1.0, double(cleaned.number_of_edges()));
      // false only means that some faces could not be improved
      PMP::experimental::remove_almost_degenerate_faces(cleaned, std::cos(160.0 * CGAL_PI / 180.0),
                                                        8.0, 0.5 * mean);
      cleaned.collect_garbage();
      if (CGAL::is_closed(cleaned) && !PMP::does_self_intersect(cleaned)) m = std::move(cleaned);
    }
    out = fromMesh(m);
    if (out.F.rows() > maxFaces) {
      error = "simplification stopped at " + std::to_string(out.F.rows()) + " triangles (target " +
              std::to_string(maxFaces) + ")";
      return false;
    }
    return true;
  } catch (const std::exception& e) {
    error = std::string("simplification failed: ") + e.what();
    return false;
  }
}

bool voxelizeSurface(const TriSurface& S, double dx, VoxelGrid& G, std::string& error) {
  if (!(dx > 0) || !std::isfinite(dx)) {
    error = "voxel size must be a positive number";
    return false;
  }
  if (S.V.rows() == 0 || S.F.rows() == 0) {
    error = "surface has no triangles";
    return false;
  }
  try {
    Eigen::RowVector3d lo = S.V.colwise().minCoeff(), hi = S.V.colwise().maxCoeff();
    int n[3];
    double cells = 1;
    for (int c = 0; c < 3; ++c) {
      double k = std::ceil((hi(c) - lo(c)) / dx);
      if (k < 1) k = 1;
      n[c] = int(std::min(k, 1e6)) + 2;  // one voxel of padding on each side
      cells *= n[c];
    }
    if (cells > 2e8) {
      error = "voxel grid of " + std::to_string(n[0]) + " x " + std::to_string(n[1]) + " x " +
              std::to_string(n[2]) + " is too large: use a larger --dx";
      return false;
    }
    Mesh m;
    if (!toMesh(S, m, error)) return false;
    CGAL::Side_of_triangle_mesh<Mesh, K> inside(m);
    G.origin = lo.transpose() - Eigen::Vector3d::Constant(dx);
    G.dx = dx;
    G.nx = n[0];
    G.ny = n[1];
    G.nz = n[2];
    G.filled.assign(size_t(n[0]) * n[1] * n[2], 0);
    for (int i = 0; i < n[0]; ++i)
      for (int j = 0; j < n[1]; ++j)
        for (int k = 0; k < n[2]; ++k) {
          Point p(G.origin.x() + dx * (i + 0.5), G.origin.y() + dx * (j + 0.5),
                  G.origin.z() + dx * (k + 0.5));
          G.filled[(size_t(i) * n[1] + j) * n[2] + k] = inside(p) == CGAL::ON_BOUNDED_SIDE;
        }
    if (G.filledCount() == 0) {
      error = "no voxel center lies inside the surface: use a smaller --dx";
      return false;
    }
    return true;
  } catch (const std::exception& e) {
    error = std::string("voxelization failed: ") + e.what();
    return false;
  }
}

}  // namespace deform
