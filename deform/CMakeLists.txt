# scad_deform: tet meshes (TetGen, voxels, mesh files), operators, weights, LBS.
#
# Departure from DESIGN.md's table (Eigen/TetGen only): the meshing code also links CGAL, for
# the self-intersection test, edge-collapse simplification and exact inside/outside tests
# (Side_of_triangle_mesh). CGAL is kept private: only deform/src/surface_cgal.cpp includes it,
# and no public header mentions a CGAL type.
file(GLOB deform_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(scad_deform STATIC ${deform_sources})
target_include_directories(scad_deform
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CGAL REQUIRED)
find_package(Threads REQUIRED)
find_library(TETGEN_LIBRARY NAMES tet REQUIRED)
find_path(TETGEN_INCLUDE_DIR tetgen.h REQUIRED)
# CHOLMOD (libsuitesparse-dev) for the weights' sparse factorizations (Eigen's CholmodSupport).
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(CHOLMOD_LIBRARY NAMES cholmod REQUIRED)

target_compile_definitions(scad_deform PRIVATE TETLIBRARY)
target_include_directories(scad_deform SYSTEM PRIVATE ${TETGEN_INCLUDE_DIR} ${CHOLMOD_INCLUDE_DIR})
target_link_libraries(scad_deform
  PUBLIC Eigen3::Eigen
  PRIVATE CGAL::CGAL ${TETGEN_LIBRARY} ${CHOLMOD_LIBRARY} Threads::Threads)
