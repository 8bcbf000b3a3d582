# deform tests. Meshing tests (test_mesh_*.cpp, test_voxel*.cpp, test_tetgen*.cpp, CLI scripts
# *_cli.sh) belong to the meshing engineer; the weights engineer appends theirs below.
# Tests that read ../shared skip (GTEST_SKIP) when SCADFORM_SHARED_DIR does not exist.

# deform_tests(TARGET PATTERN...): one GoogleTest executable of the test files matching the
# patterns (relative to this folder), linked with scad_deform and told SCADFORM_SHARED_DIR.
function(deform_tests target)
  list(TRANSFORM ARGN PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
  file(GLOB sources CONFIGURE_DEPENDS ${ARGN})
  add_executable(${target} ${sources})
  target_link_libraries(${target} PRIVATE scad_deform GTest::gtest_main)
  target_compile_definitions(${target} PRIVATE SCADFORM_SHARED_DIR="${SCADFORM_SHARED_DIR}")
  gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60)
endfunction()

# deform_cli_test(NAME SCRIPT [PROPERTY VALUE...]): `bash SCRIPT SCADFORM SHARED_DIR BINARY_DIR`
# when the scadform executable is built, with a 300 s timeout and the extra properties.
function(deform_cli_test name script)
  if(TARGET scadform)
    add_test(NAME ${name}
      COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${script} $<TARGET_FILE:scadform>
              ${SCADFORM_SHARED_DIR} ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(${name} PROPERTIES TIMEOUT 300 ${ARGN})
  endif()
endfunction()

deform_tests(deform_mesh_tests test_mesh_*.cpp test_voxel*.cpp test_tetgen*.cpp test_surface*.cpp)
deform_cli_test(deform_tetra_cli tetra_cli.sh)

# --- weights engineer: operators, weights, BBW, LBS, file formats (test_op_*, test_weights*,
# test_bbw*, test_lbs*, test_formats*, test_qp*), and the weights/deform CLI script.
deform_tests(deform_weights_tests test_op_*.cpp test_weights*.cpp test_bbw*.cpp test_lbs*.cpp
             test_formats*.cpp test_qp*.cpp)
# test_qp_solver.cpp tests the library's internal QP solver (deform/src/qp_solver.h) directly
target_include_directories(deform_weights_tests PRIVATE ${PROJECT_SOURCE_DIR}/deform/src)
deform_cli_test(deform_weights_cli weights_cli.sh SKIP_RETURN_CODE 77)
