// csg: turns the interpreter's node tree into geometry — OpenSCAD's tessellation of
// primitives, 2D booleans and offsets through Clipper, exact 3D booleans through CGAL Nef
// polyhedra behind csg::Backend, hull, minkowski, extrusions — and reads/writes STL/OFF/OBJ.
// CGAL and Clipper types never appear here: meshes cross the boundary as plain indexed arrays.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "interpreter/interpreter.h"

namespace csg {

/// A plain indexed triangle mesh (the type that crosses library boundaries).
struct Mesh {
  std::vector<std::array<double, 3>> vertices;
  std::vector<std::array<int, 3>> triangles;  // counter-clockwise seen from outside
};

// ===== 3D: evaluation, Nef backend, hull, minkowski, import/export (section owned by the 3D engineer) =====

// ===== 2D: Clipper booleans and offsets, extrusions, projection, surface (section owned by the 2D engineer) =====

}  // namespace csg
