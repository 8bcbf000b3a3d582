// `scadform tetra` and `scadform voxelize`: thin wrappers over deform's input loader, TetGen
// meshing, voxel grids and mesh writers. Argument parsing only; the work is in deform/.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>

#include "commands.h"
#include "deform/deform.h"
#include "deform_input.h"

namespace scadform {
namespace {

const char* kTetraUsage =
    "usage: scadform tetra IN -o OUT.{mesh,vtk,node,ele,stl,off,obj} [--switches S]\n"
    "                      [--refine] [--handles H.txt] [--voxel-split 5|6] [--voxel D]\n"
    "                      [--max-faces N]\n"
    "       scadform tetra --vertices V.txt --tets T.txt -o OUT ...\n"
    "  IN: .scad/.stl/.off/.obj (TetGen, default switches pq1.414Y), .mesh, .node/.ele, .vtk,\n"
    "      a homework voxel_info.txt\n"
    "  --refine: a surface of fewer than 2000 vertices is meshed with a volume bound and\n"
    "      without Y (as the viewer does), so that it has vertices to bend with\n";
const char* kVoxelizeUsage =
    "usage: scadform voxelize IN.{scad,stl,off,obj} --dx D -o OUT_voxel_info.txt\n";

// Reads a handles file and the positions to insert for it (geometryOf).
bool loadHandles(const std::string& path, deform::HandleGeometry& G, int& count,
                 std::string& error) {
  deform::Handles H;
  if (!deform::readHandles(path, H, error)) return false;
  G = geometryOf(H);
  count = H.count();
  return true;
}

int tetraCommand(int argc, char** argv) {
  deform::InputSpec in;
  std::string out, handlesPath;
  for (int i = 1; i < argc; ++i) {
    const int input = parseInputOption(argc, argv, i, kTetraUsage, in);
    if (input > 0) return input;
    if (input == 0) continue;
    const std::string a = argv[i];
    if (a == "-o" || a == "--output") {
      if (!optionValue(argc, argv, i, out)) return usage(kTetraUsage, "-o needs a file name");
    } else if (a == "--handles") {
      if (!optionValue(argc, argv, i, handlesPath))
        return usage(kTetraUsage, "--handles needs a file name");
    } else if (a == "-h" || a == "--help") {
      std::cout << kTetraUsage;
      return 0;
    } else if (!a.empty() && a[0] == '-' && a != "-") {
      return usage(kTetraUsage, "unknown option '" + a + "'");
    } else if (in.path.empty()) {
      in.path = a;
    } else {
      return usage(kTetraUsage, "more than one input file ('" + in.path + "', '" + a + "')");
    }
  }
  if (out.empty()) return usage(kTetraUsage, "no output file (-o OUT)");
  if (in.path.empty() && in.verticesPath.empty() && in.tetsPath.empty())
    return usage(kTetraUsage, "no input file");
  std::string error;
  int handleCount = 0;
  if (!handlesPath.empty() && !loadHandles(handlesPath, in.handles, handleCount, error)) {
    std::cerr << "scadform: " << error << "\n";
    return 2;
  }
  deform::LoadedInput loaded;
  if (!loadDeformInput(in, loaded, error)) {
    std::cerr << "scadform: " << error << "\n";
    return loaded.unreadable ? 2 : 1;
  }
  for (const std::string& n : loaded.notes) std::cerr << "scadform: " << n << "\n";
  if (!deform::writeTetMesh(out, loaded.mesh, error)) {
    std::cerr << "scadform: " << error << "\n";
    return 1;
  }
  std::ostream& summary = out == "-" ? std::cerr : std::cout;
  char secs[32];
  std::snprintf(secs, sizeof secs, "%.3f", loaded.seconds);
  summary << "tetra: " << loaded.mesh.V.rows() << " vertices, " << loaded.mesh.T.rows() << " tets, "
          << handleCount << " handles, " << secs << " s\n";
  return 0;
}

int voxelizeCommand(int argc, char** argv) {
  std::string in, out;
  double dx = 0;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "-o" || a == "--output") {
      if (i + 1 >= argc) return usage(kVoxelizeUsage, "-o needs a file name");
      out = argv[++i];
    } else if (a == "--dx") {
      if (i + 1 >= argc || !parseNumber(argv[i + 1], dx) || !(dx > 0))
        return usage(kVoxelizeUsage, "--dx needs a positive voxel size");
      ++i;
    } else if (a == "-h" || a == "--help") {
      std::cout << kVoxelizeUsage;
      return 0;
    } else if (!a.empty() && a[0] == '-' && a != "-") {
      return usage(kVoxelizeUsage, "unknown option '" + a + "'");
    } else if (in.empty()) {
      in = a;
    } else {
      return usage(kVoxelizeUsage, "more than one input file");
    }
  }
  if (in.empty()) return usage(kVoxelizeUsage, "no input file");
  if (out.empty()) return usage(kVoxelizeUsage, "no output file (-o OUT_voxel_info.txt)");
  if (!(dx > 0)) return usage(kVoxelizeUsage, "missing --dx D");
  auto t0 = std::chrono::steady_clock::now();
  deform::TriSurface S;
  std::string error;
  bool unreadable = true;
  if (!loadSurfaceInput(in, S, error, unreadable)) {
    std::cerr << "scadform: " << error << "\n";
    return unreadable ? 2 : 1;
  }
  deform::TriSurface C;
  deform::VoxelGrid G;
  std::vector<std::string> notes;
  if (!deform::prepareSurface(S, 0, C, notes, error) || !deform::voxelizeSurface(C, dx, G, error)) {
    std::cerr << "scadform: " << in << ": " << error << "\n";
    return 1;
  }
  for (const std::string& n : notes) std::cerr << "scadform: " << n << "\n";
  if (!deform::writeVoxelGrid(out, G, error)) {
    std::cerr << "scadform: " << error << "\n";
    return 1;
  }
  double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  char secs[32];
  std::snprintf(secs, sizeof secs, "%.3f", s);
  (out == "-" ? std::cerr : std::cout)
      << "voxelize: " << G.nx << " x " << G.ny << " x " << G.nz << " grid, " << G.filledCount()
      << " filled voxels, " << secs << " s\n";
  return 0;
}

Command tetraReg("tetra", tetraCommand);
Command voxelizeReg("voxelize", voxelizeCommand);

}  // namespace
}  // namespace scadform
