// Test helpers: run openscad (the oracle) on a snippet and read its ASCII STL, and measure our
// own meshes the same way (vertices counted as openscad prints them, 6 significant digits).
#pragma once

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "clipper_ops.h"
#include "twod.h"

namespace csg2d_test {

struct Stats {
  size_t vertices = 0, facets = 0;
  double volume = 0, area = 0;
  std::array<double, 6> bounds{0, 0, 0, 0, 0, 0};
  std::vector<std::array<double, 3>> points;  // unique vertices
};

inline bool haveOpenscad() {
  static const bool have = std::system("command -v openscad >/dev/null 2>&1") == 0;
  return have;
}

/// A scratch folder for this test process, removed at exit.
inline std::string tempDir() {
  struct Dir {
    std::string path;
    Dir() {
      char tmpl[] = "/tmp/csg2d_test_XXXXXX";
      const char* d = mkdtemp(tmpl);
      path = d ? d : "";
    }
    ~Dir() {
      if (!path.empty()) std::system(("rm -rf '" + path + "'").c_str());
    }
  };
  static Dir dir;
  return dir.path;
}

inline std::string key6(double v) {
  if (v == 0) v = 0;  // -0 prints as 0 after rounding for our purposes
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  std::string s = buf;
  if (s == "-0") s = "0";
  return s;
}

inline void accumulate(Stats* s, const std::vector<std::array<double, 3>>& tri,
                       std::set<std::string>* seen) {
  const auto &a = tri[0], &b = tri[1], &c = tri[2];
  s->volume += (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
                a[2] * (b[0] * c[1] - b[1] * c[0])) /
               6;
  const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  const double v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  const double n[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
                       u[0] * v[1] - u[1] * v[0]};
  s->area += std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]) / 2;
  s->facets++;
  for (const auto& p : tri) {
    const std::string k = key6(p[0]) + " " + key6(p[1]) + " " + key6(p[2]);
    if (seen->insert(k).second) {
      s->points.push_back(p);
      if (s->points.size() == 1) s->bounds = {p[0], p[1], p[2], p[0], p[1], p[2]};
      for (int i = 0; i < 3; ++i) {
        s->bounds[i] = std::min(s->bounds[i], p[i]);
        s->bounds[i + 3] = std::max(s->bounds[i + 3], p[i]);
      }
    }
  }
  s->vertices = seen->size();
}

/// Runs `openscad -o out.stl` on `scad`; false (with the log in `log`) when it fails or
/// writes nothing.
inline bool openscadStl(const std::string& scad, Stats* out, std::string* log = nullptr) {
  static int counter = 0;
  const std::string base = tempDir() + "/case" + std::to_string(counter++);
  {
    std::ofstream f(base + ".scad");
    f << scad << "\n";
  }
  const std::string cmd = "openscad -o " + base + ".stl " + base + ".scad >" + base + ".log 2>&1";
  const int rc = std::system(cmd.c_str());
  if (log) {
    std::ifstream l(base + ".log");
    std::stringstream ss;
    ss << l.rdbuf();
    *log = ss.str();
  }
  std::ifstream in(base + ".stl");
  if (rc != 0 || !in) return false;
  *out = Stats{};
  std::set<std::string> seen;
  std::string word;
  std::vector<std::array<double, 3>> tri;
  while (in >> word) {
    if (word != "vertex") continue;
    std::array<double, 3> p;
    in >> p[0] >> p[1] >> p[2];
    tri.push_back(p);
    if (tri.size() == 3) {
      accumulate(out, tri, &seen);
      tri.clear();
    }
  }
  return out->facets > 0;
}

/// Our mesh measured like openscad's STL (faces fan-triangulated).
inline Stats statsOf(const csg::PolyMesh& m) {
  Stats s;
  std::set<std::string> seen;
  for (const auto& f : m.faces) {
    for (size_t i = 1; i + 1 < f.size(); ++i) {
      std::vector<std::array<double, 3>> tri{f[0], f[i], f[i + 1]};
      accumulate(&s, tri, &seen);
    }
  }
  return s;
}

/// A 2D shape as a unit-height prism (what `linear_extrude(1)` of it is), for comparing 2D
/// results with openscad's STL: volume = area, vertices = 2 x outline vertices.
inline csg::PolyMesh prism(const csg::Polygon2& p) {
  csg::LinearExtrudeParams lp;
  lp.height = 1;
  return csg::linearExtrude(p, lp);
}

inline size_t outlineVertices(const csg::Polygon2& p) {
  size_t n = 0;
  for (const auto& o : p.outlines) n += o.points.size();
  return n;
}

inline double rel(double a, double b) {
  return std::fabs(a - b) / std::max(1e-12, std::max(std::fabs(a), std::fabs(b)));
}

#define REQUIRE_OPENSCAD() \
  if (!csg2d_test::haveOpenscad()) GTEST_SKIP() << "openscad not on PATH"

/// Expects our mesh to match openscad's STL for `scad`: same vertex and facet counts, volume,
/// area and bounds within `tol` (relative / absolute for bounds).
inline void expectSameSolid(const std::string& scad, const csg::PolyMesh& ours, double tol = 1e-5,
                            bool counts = true) {
  Stats theirs;
  std::string log;
  ASSERT_TRUE(openscadStl(scad, &theirs, &log)) << scad << "\n" << log;
  const Stats mine = statsOf(ours);
  if (counts) {
    EXPECT_EQ(mine.vertices, theirs.vertices) << scad;
    EXPECT_EQ(mine.facets, theirs.facets) << scad;
  }
  EXPECT_LT(rel(mine.volume, theirs.volume), tol)
      << scad << " ours " << mine.volume << " openscad " << theirs.volume;
  EXPECT_LT(rel(mine.area, theirs.area), tol)
      << scad << " ours " << mine.area << " openscad " << theirs.area;
  for (int i = 0; i < 6; ++i)
    EXPECT_NEAR(mine.bounds[i], theirs.bounds[i], 1e-5 * (1 + std::fabs(theirs.bounds[i])))
        << scad << " bound " << i;
}

}  // namespace csg2d_test
