# Unit tests of the 2D half of csg/ (Clipper booleans/offsets, primitives, triangulation,
# extrusions, projection, surface). Expected values come from running `openscad` (2021.01) on
# the same shapes at test time; those comparisons skip when openscad is not on PATH.
if(NOT TARGET scad_csg)
  return()
endif()
file(GLOB csg2d_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(csg2d_tests ${csg2d_test_sources})
target_include_directories(csg2d_tests PRIVATE ${CMAKE_SOURCE_DIR}/csg/src)
target_link_libraries(csg2d_tests PRIVATE scad_csg GTest::gtest GTest::gtest_main)
gtest_discover_tests(csg2d_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)
