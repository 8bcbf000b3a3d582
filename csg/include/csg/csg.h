// csg: turns the interpreter's node tree into geometry — OpenSCAD's tessellation of
// primitives, 2D booleans and offsets through Clipper, exact 3D booleans through CGAL Nef
// polyhedra behind csg::Backend, hull, minkowski, extrusions — and reads/writes STL/OFF/OBJ.
// CGAL and Clipper types never appear here: meshes cross the boundary as plain indexed arrays.
#pragma once

#include <array>
#include <functional>
#include <string>
#include <vector>

#include "interpreter/interpreter.h"

namespace csg {

/// A plain indexed triangle mesh (the type that crosses library boundaries).
struct Mesh {
  std::vector<std::array<double, 3>> vertices;
  std::vector<std::array<int, 3>> triangles;  // counter-clockwise seen from outside
};

// ===== 3D: evaluation, Nef backend, hull, minkowski, import/export (section owned by the 3D
// engineer) =====

/// The result of turning a node tree into geometry.
struct RenderResult {
  /// 0: geometry produced (possibly empty); 1: a geometry error (openscad's exit code 1).
  int status = 0;
  /// 0: the top-level object is empty; 2: a 2D shape (`outlines`); 3: a solid (`mesh`).
  int dimension = 0;
  Mesh mesh;
  std::vector<std::vector<std::array<double, 2>>> outlines;  // 2D result, holes clockwise
  std::string error;                                         // set when status != 0
};

/// Receives every geometry diagnostic line, formatted as openscad prints it
/// ("WARNING: ...", "ERROR: ...").
using DiagnosticSink = std::function<void(const std::string& line)>;

/// Evaluates the node tree with exact booleans (Nef backend); each 3D polygon facet of the
/// result is triangulated for `mesh`.
RenderResult render(const scad::Node& root, const DiagnosticSink& sink);

struct RenderOptions {
  /// The folder of the main .scad file: relative import()/surface() paths resolve against
  /// it (plus the folder part of the node's location, which is relative to it). Empty: the
  /// current directory.
  std::string baseDirectory;
};
RenderResult render(const scad::Node& root, const DiagnosticSink& sink,
                    const RenderOptions& options);

enum class MeshFormat { AsciiStl, BinaryStl, Off, Obj };
/// Picks the format from a name ("asciistl", "binstl", "off", "obj", "stl") or returns false.
bool meshFormatFromName(const std::string& name, MeshFormat* format);
/// Serializes a mesh; ASCII STL is byte-compatible with openscad 2021.01's writer.
std::string formatMesh(const Mesh& mesh, MeshFormat format);
/// Writes via a temporary file and a rename ("-" = stdout). False with `error` set on failure.
bool writeMeshFile(const Mesh& mesh, const std::string& path, MeshFormat format,
                   std::string* error);
/// Reads an STL (ASCII or binary), OFF or OBJ mesh (polygons fan-triangulated). False with a
/// message naming the file on failure (missing, truncated, NaN coordinates, no faces).
bool readMeshFile(const std::string& path, Mesh* mesh, std::string* error);

/// Invariants of a closed triangle mesh (volume and area of the triangles as given).
double meshVolume(const Mesh& mesh);
double meshArea(const Mesh& mesh);
/// Axis-aligned bounds: {minx, miny, minz, maxx, maxy, maxz}; zeros for an empty mesh.
std::array<double, 6> meshBounds(const Mesh& mesh);

// ===== 2D: Clipper booleans and offsets, extrusions, projection, surface (section owned by the 2D
// engineer) =====

}  // namespace csg
