// Geometry export for the render command: STL (ASCII/binary), OFF, OBJ and --summary's JSON.
// Registers itself with the render command (cli/commands.h), so render_command.cpp does not
// depend on csg/.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "commands.h"
#include "csg/csg.h"

namespace scadform {
namespace {

using Clock = std::chrono::steady_clock;

double seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

std::string jsonNumber(double d) {
  if (!std::isfinite(d)) return "null";
  char buf[40];
  snprintf(buf, sizeof buf, "%.10g", d);
  return buf;
}

/// The folder of the main .scad file ("." when it has none).
std::string directoryOf(const std::string& file) {
  size_t slash = file.find_last_of('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? std::string("/") : file.substr(0, slash);
}

int exportGeometryTo(const scad::Node& root, const std::string& outPath, const std::string& format,
                     bool summary, const GeometryExportContext& context);

// A failed render removes an existing output file, so no stale result survives it.
int exportGeometry(const scad::Node& root, const std::string& outPath, const std::string& format,
                   bool summary, const GeometryExportContext& context) {
  int rc = exportGeometryTo(root, outPath, format, summary, context);
  if (rc != 0 && outPath != "-") std::remove(outPath.c_str());
  return rc;
}

int exportGeometryTo(const scad::Node& root, const std::string& outPath, const std::string& format,
                     bool summary, const GeometryExportContext& context) {
  Clock::time_point t0 = Clock::now();
  csg::MeshFormat fmt;
  if (!csg::meshFormatFromName(format, &fmt)) {
    std::cerr << "scadform: unknown export format '" << format << "'\n";
    return 2;
  }
  csg::RenderOptions options;
  options.baseDirectory = directoryOf(context.mainFile);
  csg::RenderResult r = csg::render(
      root, [](const std::string& line) { std::cerr << line << '\n'; }, options);
  Clock::time_point t1 = Clock::now();
  if (r.status != 0) return 1;
  if (r.dimension == 0) {
    std::cerr << "Current top level object is empty.\n";
    return 1;
  }
  if (r.dimension != 3) {
    std::cerr << "Current top level object is not a 3D object.\n";
    return 1;
  }
  std::string err;
  if (!csg::writeMeshFile(r.mesh, outPath, fmt, &err)) {
    std::cerr << "ERROR: " << err << '\n';
    return 1;
  }
  Clock::time_point t2 = Clock::now();
  if (summary) {
    auto b = csg::meshBounds(r.mesh);
    std::ostringstream js;
    js << "{\"vertices\": " << r.mesh.vertices.size() << ", \"facets\": " << r.mesh.triangles.size()
       << ", \"volume\": " << jsonNumber(csg::meshVolume(r.mesh))
       << ", \"area\": " << jsonNumber(csg::meshArea(r.mesh)) << ", \"bbox\": {\"min\": ["
       << jsonNumber(b[0]) << ", " << jsonNumber(b[1]) << ", " << jsonNumber(b[2])
       << "], \"max\": [" << jsonNumber(b[3]) << ", " << jsonNumber(b[4]) << ", "
       << jsonNumber(b[5]) << "]}, \"seconds\": {\"parse\": " << jsonNumber(context.parseSeconds)
       << ", \"evaluate\": " << jsonNumber(context.evaluateSeconds)
       << ", \"geometry\": " << jsonNumber(seconds(t0, t1))
       << ", \"export\": " << jsonNumber(seconds(t1, t2)) << "}}\n";
    // With -o - the mesh owns stdout; the summary then goes to stderr.
    (outPath == "-" ? std::cerr : std::cout) << js.str();
  }
  return 0;
}

const GeometryExporterRegistration reg(exportGeometry);

}  // namespace
}  // namespace scadform
