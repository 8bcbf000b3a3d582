# scad_csg: node tree -> geometry. 3D (Nef booleans, hull, minkowski, import/export) and 2D
# (Clipper booleans, offsets, extrusions) live in csg/src/*.cpp; CGAL headers are confined to
# a few .cpp files because they are slow to compile.
file(GLOB csg_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)

# Until the 2D half defines its hooks (geometry.h: evaluate2D, boolean2D, ...), link a stub
# that reports 2D nodes as unsupported, so the library always links.
set(csg_have_2d FALSE)
foreach(src ${csg_sources})
  file(STRINGS ${src} hits REGEX "^Geometry evaluate2D\\(")
  if(hits)
    set(csg_have_2d TRUE)
  endif()
endforeach()
if(NOT csg_have_2d)
  list(APPEND csg_sources ${CMAKE_CURRENT_SOURCE_DIR}/src/stubs/twod_stub.cpp)
endif()

find_package(CGAL REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CLIPPER REQUIRED polyclipping)

add_library(scad_csg STATIC ${csg_sources})
target_include_directories(scad_csg
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src ${CLIPPER_INCLUDE_DIRS})
target_link_libraries(scad_csg PUBLIC scad_interpreter PRIVATE CGAL::CGAL gmp mpfr ${CLIPPER_LIBRARIES})
# CGAL's Nef code trips -Wextra in its own headers; keep our warnings, silence theirs.
target_compile_options(scad_csg PRIVATE -Wno-deprecated-declarations)
