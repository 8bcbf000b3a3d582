# Geometry conformance: every tests/geometry/*.scad is rendered by scadform and by openscad
# (live, skipped when openscad is absent) and compared by stl_compare (CGAL); the models in
# malformed/ check messages and exit codes of bad input.
find_package(CGAL REQUIRED)
add_executable(stl_compare stl_compare.cpp)
target_link_libraries(stl_compare PRIVATE CGAL::CGAL gmp mpfr)
target_compile_options(stl_compare PRIVATE -Wno-deprecated-declarations)

if(TARGET scadform)
  file(GLOB geometry_models CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.scad)
  foreach(model ${geometry_models})
    get_filename_component(name ${model} NAME_WE)
    add_test(NAME geometry.${name}
      COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/run_model.sh $<TARGET_FILE:scadform>
              $<TARGET_FILE:stl_compare> ${model} ${CMAKE_CURRENT_BINARY_DIR}/out)
    set_tests_properties(geometry.${name} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
  endforeach()
  add_test(NAME geometry.cli_formats
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli_formats.sh $<TARGET_FILE:scadform>
            ${CMAKE_CURRENT_BINARY_DIR}/cli)
  file(GLOB malformed_models CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/malformed/*.scad)
  foreach(model ${malformed_models})
    get_filename_component(name ${model} NAME_WE)
    add_test(NAME geometry.malformed.${name}
      COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/run_malformed.sh $<TARGET_FILE:scadform> ${model}
              ${CMAKE_CURRENT_BINARY_DIR}/malformed)
    set_tests_properties(geometry.malformed.${name} PROPERTIES TIMEOUT 120)
  endforeach()
endif()

# Unit tests of the csg 3D library on hand-built node trees.
file(GLOB geometry_unit_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
if(geometry_unit_tests AND TARGET scad_csg)
  add_executable(csg3d_tests ${geometry_unit_tests})
  target_link_libraries(csg3d_tests PRIVATE scad_csg GTest::gtest_main)
  # White-box: the tests call the private fragment rule and degree trig too.
  target_include_directories(csg3d_tests PRIVATE ${CMAKE_SOURCE_DIR}/csg/src)
  target_compile_definitions(csg3d_tests PRIVATE
    SCADFORM_GEOMETRY_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  gtest_discover_tests(csg3d_tests TEST_PREFIX geometry.unit.)
endif()
