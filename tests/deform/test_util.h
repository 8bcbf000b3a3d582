// Helpers shared by the deform meshing tests.
#pragma once

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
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
