# deform tests. Meshing tests (test_mesh_*.cpp, test_voxel*.cpp, test_tetgen*.cpp, CLI scripts
# *_cli.sh) belong to the meshing engineer; the weights engineer appends theirs below.
# Tests that read ../shared skip (GTEST_SKIP) when SCADFORM_SHARED_DIR does not exist.
file(GLOB deform_mesh_tests CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/test_mesh_*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/test_voxel*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/test_tetgen*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/test_surface*.cpp)
add_executable(deform_mesh_tests ${deform_mesh_tests})
target_link_libraries(deform_mesh_tests PRIVATE scad_deform GTest::gtest_main)
target_compile_definitions(deform_mesh_tests PRIVATE
  SCADFORM_SHARED_DIR="${SCADFORM_SHARED_DIR}")
gtest_discover_tests(deform_mesh_tests DISCOVERY_TIMEOUT 60)
if(TARGET scadform)
  add_test(NAME deform_tetra_cli
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tetra_cli.sh $<TARGET_FILE:scadform>
            ${SCADFORM_SHARED_DIR} ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(deform_tetra_cli PROPERTIES TIMEOUT 300)
endif()

# --- weights engineer: operators, weights, BBW, LBS, file formats (test_op_*, test_weights*,
# test_bbw*, test_lbs*, test_formats*, test_qp*), and the weights/deform CLI script.
file(GLOB deform_weights_tests CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/test_op_*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/test_weights*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/test_bbw*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/test_lbs*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/test_formats*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/test_qp*.cpp)
add_executable(deform_weights_tests ${deform_weights_tests})
target_link_libraries(deform_weights_tests PRIVATE scad_deform GTest::gtest_main)
# test_qp_solver.cpp tests the library's internal QP solver (deform/src/qp_solver.h) directly
target_include_directories(deform_weights_tests PRIVATE ${PROJECT_SOURCE_DIR}/deform/src)
target_compile_definitions(deform_weights_tests PRIVATE
  SCADFORM_SHARED_DIR="${SCADFORM_SHARED_DIR}")
gtest_discover_tests(deform_weights_tests DISCOVERY_TIMEOUT 60)
if(TARGET scadform)
  add_test(NAME deform_weights_cli
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/weights_cli.sh $<TARGET_FILE:scadform>
            ${SCADFORM_SHARED_DIR} ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(deform_weights_cli PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
endif()
