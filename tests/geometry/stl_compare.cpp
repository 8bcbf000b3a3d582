// stl_compare: checks that two STL files (ours and openscad's) describe the same solid.
//
//   stl_compare OURS.stl THEIRS.stl [--counts] [--tol T] [--same-defects]
//
// Both meshes must be closed (every edge shared by exactly two triangles in opposite
// directions) and free of self-intersections; volume, area and bounding box must agree within
// T relative (default 1e-5); the two-sided Hausdorff distance (sampled, CGAL) must stay within
// T of the bounding-box diagonal. --counts also requires equal vertex and facet counts (for a
// single primitive, whose tessellation must match OpenSCAD's). --same-defects accepts
// self-intersections when both meshes have them (a model whose 6-digit STL export rounds
// near-coincident vertices together in both programs). Prints one line of figures.
// Exit: 0 match, 1 mismatch, 2 unreadable input.
//
// The STL reader here is independent of csg/ on purpose: the tool checks csg's writer.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/distance.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using SurfaceMesh = CGAL::Surface_mesh<Point>;
namespace PMP = CGAL::Polygon_mesh_processing;

struct Soup {
  std::vector<std::array<double, 3>> v;
  std::vector<std::array<size_t, 3>> t;
};

bool readStl(const std::string& path, Soup* s, std::string* err) {
  std::ifstream f(path, std::ios::binary);
  if (!f) {
    *err = "cannot open " + path;
    return false;
  }
  std::stringstream buf;
  buf << f.rdbuf();
  std::string data = buf.str();
  std::vector<std::array<double, 3>> corners;
  bool binary = data.compare(0, 5, "solid") != 0;
  if (!binary && data.size() >= 84) {
    uint32_t n;
    memcpy(&n, data.data() + 80, 4);
    if (84 + 50ull * n == data.size()) binary = true;
  }
  if (binary) {
    if (data.size() < 84) {
      *err = path + ": truncated binary STL";
      return false;
    }
    uint32_t n;
    memcpy(&n, data.data() + 80, 4);
    if (data.size() < 84 + 50ull * n) {
      *err = path + ": truncated binary STL";
      return false;
    }
    for (uint32_t i = 0; i < n; ++i) {
      for (int k = 0; k < 3; ++k) {
        std::array<double, 3> p;
        for (int j = 0; j < 3; ++j) {
          float x;
          memcpy(&x, data.data() + 84 + 50ull * i + 12 + 12 * k + 4 * j, 4);
          p[j] = x;
        }
        corners.push_back(p);
      }
    }
  } else {
    std::istringstream in(data);
    std::string w;
    while (in >> w) {
      if (w == "vertex") {
        std::array<double, 3> p;
        if (!(in >> p[0] >> p[1] >> p[2])) {
          *err = path + ": bad vertex";
          return false;
        }
        corners.push_back(p);
      }
    }
    if (corners.size() % 3) {
      *err = path + ": vertex count not a multiple of 3";
      return false;
    }
  }
  std::map<std::array<double, 3>, size_t> index;
  for (size_t i = 0; i < corners.size(); i += 3) {
    std::array<size_t, 3> tri;
    for (int k = 0; k < 3; ++k) {
      auto it = index.find(corners[i + k]);
      if (it == index.end()) {
        it = index.emplace(corners[i + k], s->v.size()).first;
        s->v.push_back(corners[i + k]);
      }
      tri[k] = it->second;
    }
    s->t.push_back(tri);
  }
  return true;
}

struct Figures {
  double volume = 0, area = 0;
  std::array<double, 6> box{0, 0, 0, 0, 0, 0};
  bool closed = false, manifold = false, selfIntersects = false, meshOk = false;
  SurfaceMesh mesh;
};

Figures measure(const Soup& s) {
  Figures f;
  if (!s.v.empty()) {
    f.box = {s.v[0][0], s.v[0][1], s.v[0][2], s.v[0][0], s.v[0][1], s.v[0][2]};
  }
  for (const auto& p : s.v) {
    for (int i = 0; i < 3; ++i) {
      f.box[i] = std::min(f.box[i], p[i]);
      f.box[i + 3] = std::max(f.box[i + 3], p[i]);
    }
  }
  std::map<std::pair<size_t, size_t>, int> directed;
  for (const auto& t : s.t) {
    const auto &a = s.v[t[0]], &b = s.v[t[1]], &c = s.v[t[2]];
    f.volume += (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
                 a[2] * (b[0] * c[1] - b[1] * c[0])) /
                6;
    double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
    double v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    double n[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
    f.area += std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]) / 2;
    for (int k = 0; k < 3; ++k) ++directed[{t[k], t[(k + 1) % 3]}];
  }
  // Closed (watertight): every edge is used as often in one direction as in the other.
  // Manifold: exactly once each way. Where several solids meet at one edge (valid OpenSCAD
  // output) the mesh is closed but not manifold.
  f.closed = !s.t.empty();
  f.manifold = true;
  for (const auto& kv : directed) {
    auto rev = directed.find({kv.first.second, kv.first.first});
    int back = rev == directed.end() ? 0 : rev->second;
    if (kv.second != back) f.closed = false;
    if (kv.second != 1 || back != 1) f.manifold = false;
  }
  std::vector<Point> pts;
  for (const auto& p : s.v) pts.emplace_back(p[0], p[1], p[2]);
  std::vector<std::vector<size_t>> polys;
  for (const auto& t : s.t) polys.push_back({t[0], t[1], t[2]});
  // Meshes where several solids meet at an edge are valid OpenSCAD output but not
  // 2-manifold; orient_polygon_soup duplicates those vertices so the mesh can still be built.
  PMP::orient_polygon_soup(pts, polys);
  PMP::polygon_soup_to_polygon_mesh(pts, polys, f.mesh);
  f.meshOk = f.mesh.number_of_faces() > 0;
  // Self-intersection is only meaningful on a manifold: at a non-manifold edge the split
  // copies of the shared vertices coincide and would be reported as touching.
  if (f.meshOk && f.manifold) f.selfIntersects = PMP::does_self_intersect(f.mesh);
  return f;
}

bool near(double a, double b, double tol, double scale) {
  return std::fabs(a - b) <= tol * std::max({std::fabs(a), std::fabs(b), scale, 1e-30});
}

}  // namespace

int main(int argc, char** argv) {
  std::string a, b;
  bool counts = false, sameDefects = false;
  double tol = 1e-5;
  for (int i = 1; i < argc; ++i) {
    std::string s = argv[i];
    if (s == "--counts") {
      counts = true;
    } else if (s == "--same-defects") {
      sameDefects = true;
    } else if (s == "--tol" && i + 1 < argc) {
      tol = std::atof(argv[++i]);
    } else if (a.empty()) {
      a = s;
    } else if (b.empty()) {
      b = s;
    } else {
      std::cerr << "usage: stl_compare OURS.stl THEIRS.stl [--counts] [--tol T] [--same-defects]\n";
      return 2;
    }
  }
  if (b.empty()) {
    std::cerr << "usage: stl_compare OURS.stl THEIRS.stl [--counts] [--tol T] [--same-defects]\n";
    return 2;
  }
  Soup sa, sb;
  std::string err;
  if (!readStl(a, &sa, &err) || !readStl(b, &sb, &err)) {
    std::cerr << "stl_compare: " << err << "\n";
    return 2;
  }
  Figures fa = measure(sa), fb = measure(sb);
  std::vector<std::string> fails;
  if (sa.t.empty() && sb.t.empty()) {
    std::cout << "both empty\n";
    return 0;
  }
  double diag = std::sqrt(std::pow(fb.box[3] - fb.box[0], 2) + std::pow(fb.box[4] - fb.box[1], 2) +
                          std::pow(fb.box[5] - fb.box[2], 2));
  if (!fa.closed) fails.push_back("ours not closed");
  if (!fb.closed) fails.push_back("openscad's not closed");
  if (fa.manifold != fb.manifold) fails.push_back("manifoldness differs");
  if (sameDefects && fa.selfIntersects && fb.selfIntersects) {
    std::cout << "(both self-intersect) ";
  } else {
    if (fa.selfIntersects) fails.push_back("ours self-intersects");
    if (fb.selfIntersects) fails.push_back("openscad's self-intersects");
  }
  if (counts && (sa.v.size() != sb.v.size() || sa.t.size() != sb.t.size())) {
    fails.push_back("counts differ");
  }
  if (!near(fa.volume, fb.volume, tol, 0)) fails.push_back("volume");
  if (!near(fa.area, fb.area, tol, 0)) fails.push_back("area");
  for (int i = 0; i < 6; ++i) {
    if (!near(fa.box[i], fb.box[i], tol, diag)) {
      fails.push_back("bbox");
      break;
    }
  }
  double hausdorff = -1;
  if (fa.meshOk && fb.meshOk) {
    auto np = PMP::parameters::number_of_points_on_faces(3000).random_seed(7);
    double h1 = PMP::approximate_Hausdorff_distance<CGAL::Sequential_tag>(fa.mesh, fb.mesh, np);
    double h2 = PMP::approximate_Hausdorff_distance<CGAL::Sequential_tag>(fb.mesh, fa.mesh, np);
    hausdorff = std::max(h1, h2);
    if (!(hausdorff <= tol * diag)) fails.push_back("hausdorff");
  } else {
    fails.push_back("mesh not buildable");
  }
  std::cout.precision(9);
  std::cout << "vertices " << sa.v.size() << "/" << sb.v.size() << " facets " << sa.t.size() << "/"
            << sb.t.size() << " volume " << fa.volume << "/" << fb.volume << " area " << fa.area
            << "/" << fb.area << (fa.manifold ? "" : " non-manifold") << " hausdorff/diag "
            << (diag > 0 ? hausdorff / diag : hausdorff);
  if (fails.empty()) {
    std::cout << " OK\n";
    return 0;
  }
  std::cout << " FAIL:";
  for (const auto& f : fails) std::cout << " [" << f << "]";
  std::cout << "\n";
  return 1;
}
