// Helpers shared by the deform meshing tests.
#pragma once

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <string>

inline std::string sharedDir() { return SCADFORM_SHARED_DIR; }
inline bool fileExists(const std::string& p) {
  struct stat st;
  return ::stat(p.c_str(), &st) == 0;
}
/// The homework data file, or GTEST_SKIP when ../shared is absent.
#define HW3_FILE(var, rel)                                \
  const std::string var = sharedDir() + "/data/hw3/" rel; \
  if (!fileExists(var)) GTEST_SKIP() << "shared data absent: " << var;

/// A fresh scratch directory for one test.
inline std::string scratchDir() {
  const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string d = std::string(::testing::TempDir()) + "scadform_deform_" + info->test_suite_name() +
                  "_" + info->name() + "_" + std::to_string(::getpid());
  ::mkdir(d.c_str(), 0755);
  return d;
}
inline void writeText(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

#include <sstream>
#include <vector>

#include "deform/deform.h"

/// Test-only reading of a homework handles file's positions (block 1) and bone edges (block 3);
/// the library's parser (readHandles) belongs to the weights code.
inline deform::HandleGeometry readHandlePositions(const std::string& path) {
  std::ifstream in(path);
  std::vector<double> x;
  double d;
  while (in >> d) x.push_back(d);
  deform::HandleGeometry H;
  size_t p = 0;
  int rows = int(x.at(p++)), cols = int(x.at(p++));
  H.P.resize(rows, cols);
  for (int i = 0; i < rows; ++i)
    for (int c = 0; c < cols; ++c) H.P(i, c) = x.at(p++);
  int np = int(x.at(p++));
  p += np;
  int br = int(x.at(p++)), bc = int(x.at(p++));
  H.B.resize(br, bc);
  for (int i = 0; i < br; ++i)
    for (int c = 0; c < bc; ++c) H.B(i, c) = int(x.at(p++));
  return H;
}

/// Axis-aligned box [lo, hi] as 12 outward triangles.
inline deform::TriSurface makeBox(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  deform::TriSurface S;
  S.V.resize(8, 3);
  for (int c = 0; c < 8; ++c)
    S.V.row(c) << (c & 4 ? hi.x() : lo.x()), (c & 2 ? hi.y() : lo.y()), (c & 1 ? hi.z() : lo.z());
  S.F.resize(12, 3);
  S.F << 0, 1, 3, 0, 3, 2,  // x = lo
      4, 6, 7, 4, 7, 5,     // x = hi
      0, 4, 5, 0, 5, 1,     // y = lo
      2, 3, 7, 2, 7, 6,     // y = hi
      0, 2, 6, 0, 6, 4,     // z = lo
      1, 5, 7, 1, 7, 3;     // z = hi
  return S;
}

/// Unit icosahedron subdivided `levels` times, projected to the sphere of radius r.
inline deform::TriSurface makeSphere(int levels, double r) {
  const double t = (1 + std::sqrt(5.0)) / 2;
  std::vector<Eigen::Vector3d> V = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0},
                                    {0, -1, t}, {0, 1, t}, {0, -1, -t}, {0, 1, -t},
                                    {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  std::vector<std::array<int, 3>> F = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                       {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                       {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                       {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (auto& v : V) v.normalize();
  for (int l = 0; l < levels; ++l) {
    std::map<std::pair<int, int>, int> mid;
    auto midpoint = [&](int a, int b) {
      auto key = std::minmax(a, b);
      auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      V.push_back((V[a] + V[b]).normalized());
      return mid[key] = int(V.size()) - 1;
    };
    std::vector<std::array<int, 3>> G;
    for (auto& f : F) {
      int a = midpoint(f[0], f[1]), b = midpoint(f[1], f[2]), c = midpoint(f[2], f[0]);
      G.push_back({f[0], a, c});
      G.push_back({f[1], b, a});
      G.push_back({f[2], c, b});
      G.push_back({a, b, c});
    }
    F = G;
  }
  deform::TriSurface S;
  S.V.resize(V.size(), 3);
  for (size_t i = 0; i < V.size(); ++i) S.V.row(i) = r * V[i].transpose();
  S.F.resize(F.size(), 3);
  for (size_t f = 0; f < F.size(); ++f) S.F.row(f) << F[f][0], F[f][1], F[f][2];
  return S;
}
