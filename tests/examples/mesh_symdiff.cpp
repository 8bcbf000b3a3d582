// mesh_symdiff A.stl B.stl [--samples N] [--max-symdiff F] [--max-hausdorff F]
//
// How far apart two closed meshes are, for matching a model against a reference mesh that was
// not made from the same triangles (the reverse-engineered lattice against the homework's
// STLs). Prints the reference volume, a Monte Carlo estimate of the symmetric-difference volume
// (points sampled uniformly in the union of the bounding boxes, each classified inside/outside
// both meshes exactly with CGAL's Side_of_triangle_mesh), and the two-sided Hausdorff distance
// (CGAL, sampled). --max-symdiff is relative to B's volume, --max-hausdorff to B's bounding-box
// diagonal. Exit: 0 within the bounds, 1 outside, 2 unreadable input.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/distance.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>

#include <cstdlib>
#include <iostream>
#include <random>
#include <string>
#include <vector>

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
namespace PMP = CGAL::Polygon_mesh_processing;

bool load(const std::string& path, Mesh& mesh) {
  std::vector<Point> points;
  std::vector<std::vector<std::size_t>> faces;
  if (!CGAL::IO::read_polygon_soup(path, points, faces) || faces.empty()) {
    std::cerr << "mesh_symdiff: cannot read a triangle mesh from " << path << '\n';
    return false;
  }
  PMP::repair_polygon_soup(points, faces);
  PMP::orient_polygon_soup(points, faces);
  PMP::polygon_soup_to_polygon_mesh(points, faces, mesh);
  if (!CGAL::is_closed(mesh)) {
    std::cerr << "mesh_symdiff: " << path << " is not closed\n";
    return false;
  }
  if (PMP::volume(mesh) < 0) PMP::reverse_face_orientations(mesh);
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::cerr << "usage: mesh_symdiff A.stl B.stl [--samples N] [--max-symdiff F] "
                 "[--max-hausdorff F]\n";
    return 2;
  }
  long samples = 400000;
  double maxSymdiff = -1, maxHausdorff = -1;
  for (int i = 3; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--samples") samples = std::atol(argv[i + 1]);
    else if (a == "--max-symdiff") maxSymdiff = std::atof(argv[i + 1]);
    else if (a == "--max-hausdorff") maxHausdorff = std::atof(argv[i + 1]);
    else {
      std::cerr << "mesh_symdiff: unknown option " << a << '\n';
      return 2;
    }
  }
  Mesh A, B;
  if (!load(argv[1], A) || !load(argv[2], B)) return 2;

  const CGAL::Bbox_3 box = PMP::bbox(A) + PMP::bbox(B), boxB = PMP::bbox(B);
  const double boxVolume =
      (box.xmax() - box.xmin()) * (box.ymax() - box.ymin()) * (box.zmax() - box.zmin());
  const CGAL::Side_of_triangle_mesh<Mesh, K> insideA(A), insideB(B);
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> ux(box.xmin(), box.xmax()), uy(box.ymin(), box.ymax()),
      uz(box.zmin(), box.zmax());
  long onlyOne = 0;
  for (long s = 0; s < samples; ++s) {
    const Point p(ux(rng), uy(rng), uz(rng));
    const bool a = insideA(p) != CGAL::ON_UNBOUNDED_SIDE;
    const bool b = insideB(p) != CGAL::ON_UNBOUNDED_SIDE;
    if (a != b) ++onlyOne;
  }
  const double symdiff = boxVolume * double(onlyOne) / double(samples);
  const double volumeB = PMP::volume(B);
  const double diag = std::sqrt(CGAL::square(boxB.xmax() - boxB.xmin()) +
                                CGAL::square(boxB.ymax() - boxB.ymin()) +
                                CGAL::square(boxB.zmax() - boxB.zmin()));
  const double hausdorff = std::max(
      PMP::approximate_Hausdorff_distance<CGAL::Sequential_tag>(A, B, CGAL::parameters::number_of_points_per_area_unit(0.5)),
      PMP::approximate_Hausdorff_distance<CGAL::Sequential_tag>(B, A, CGAL::parameters::number_of_points_per_area_unit(0.5)));
  std::cout << "volume A " << PMP::volume(A) << " B " << volumeB << "; symmetric difference ~"
            << symdiff << " (" << 100 * symdiff / volumeB << "% of B); Hausdorff " << hausdorff
            << " (" << 100 * hausdorff / diag << "% of B's diagonal)\n";
  bool ok = true;
  if (maxSymdiff >= 0 && symdiff > maxSymdiff * volumeB) ok = false;
  if (maxHausdorff >= 0 && hausdorff > maxHausdorff * diag) ok = false;
  return ok ? 0 : 1;
}
