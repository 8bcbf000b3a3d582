# The bundled examples: the reverse-engineered lattice against the homework's six STLs, and
# every example (with each of its parameter sets) against openscad.
find_package(CGAL REQUIRED)
add_executable(mesh_symdiff mesh_symdiff.cpp)
target_link_libraries(mesh_symdiff PRIVATE CGAL::CGAL gmp mpfr)
target_compile_options(mesh_symdiff PRIVATE -Wno-deprecated-declarations)

set(examples ${CMAKE_SOURCE_DIR}/examples)
foreach(n 1 2 3 4 5 6)
  add_test(NAME examples/lattice_vs_homework_${n}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/lattice_test.sh $<TARGET_FILE:scadform>
            $<TARGET_FILE:mesh_symdiff> ${SCADFORM_SHARED_DIR} parametric${n})
  set_tests_properties(examples/lattice_vs_homework_${n} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)
  add_test(NAME examples/lattice_vs_openscad_${n}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/example_test.sh $<TARGET_FILE:scadform>
            $<TARGET_FILE:stl_compare> ${examples}/parametric_lattice.scad
            ${examples}/parametric_lattice.json parametric${n})
  set_tests_properties(examples/lattice_vs_openscad_${n} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)
endforeach()
foreach(set small_coaster kitchen_trivet fine_lace)
  add_test(NAME examples/htree_trivet_${set}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/example_test.sh $<TARGET_FILE:scadform>
            $<TARGET_FILE:stl_compare> ${examples}/htree_trivet.scad ${examples}/htree_trivet.json
            ${set})
  set_tests_properties(examples/htree_trivet_${set} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)
endforeach()
add_test(NAME examples/demo
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/example_test.sh $<TARGET_FILE:scadform>
          $<TARGET_FILE:stl_compare> ${examples}/demo.scad)
set_tests_properties(examples/demo PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)
