// deform: tetrahedral meshes, skinning weights (nearest, linear, bounded biharmonic) and
// linear blend skinning. Works on plain Eigen matrices; never sees the interpreter or CGAL
// types.
//
// Shapes follow libigl's conventions: V  #V by 3 vertex positions, T  #T by 4 tetrahedra
// (zero-based vertex indices), F  #F by 3 triangles, W  #V by #handles weights.
#pragma once

#include <Eigen/Core>
#include <Eigen/Sparse>
#include <string>
#include <vector>

namespace deform {

// ===== Tet meshes: TetGen, voxel grids, mesh files (section owned by the meshing engineer) =====

// ===== Operators, weights, LBS, handle/pose/weight files (section owned by the weights engineer) =====

}  // namespace deform
