# Unit tests of the interpreter library: one executable per test file.
# Values/builtins tests link scad_values; evaluator tests link scad_interpreter.

# value_*_test.cpp and builtin_*_test.cpp: values, operators, number formatting, builtin
# functions, printExpr. Case files (value_*.scad, builtin_*.scad) sit beside their
# openscad-made expected output; regenerate with
#   cd tests/interpreter && for f in value_*.scad builtin_*.scad; do
#     openscad -o "${f%.scad}.expected.echo" "$f"; done
# (the *_random_* case files were made once by value_random_gen.py; see its header).
file(GLOB scad_value_tests CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/value*_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/builtin*_test.cpp)
foreach(test_source ${scad_value_tests})
  get_filename_component(test_name ${test_source} NAME_WE)
  add_executable(${test_name} ${test_source})
  target_link_libraries(${test_name} PRIVATE scad_values scad_grammar GTest::gtest_main)
  target_include_directories(${test_name} PRIVATE ${CMAKE_SOURCE_DIR}/interpreter/src)
  target_compile_definitions(${test_name} PRIVATE
    SCAD_VALUE_CASES_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  gtest_discover_tests(${test_name} DISCOVERY_TIMEOUT 30)
endforeach()

# eval_*_test.cpp: the evaluator, node tree and .csg dump (scad::run end to end). Their case
# files eval_*_cases.scad sit beside openscad-made expected output; regenerate with
#   cd tests/interpreter && for f in eval_*_cases.scad; do a=$(sed -n '1s#^// args:##p' "$f");
#     openscad -o "${f%.scad}.expected.echo" "$f" $a; done &&
#     openscad -o eval_tree_cases.expected.csg eval_tree_cases.scad
file(GLOB scad_eval_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/eval*_test.cpp)
foreach(test_source ${scad_eval_tests})
  get_filename_component(test_name ${test_source} NAME_WE)
  add_executable(${test_name} ${test_source})
  target_link_libraries(${test_name} PRIVATE scad_interpreter GTest::gtest_main)
  target_compile_definitions(${test_name} PRIVATE
    SCAD_EVAL_CASES_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  gtest_discover_tests(${test_name} DISCOVERY_TIMEOUT 30)
endforeach()

# The OpenSCAD-compatible command line (exit codes and .echo against openscad when on PATH).
if(TARGET scadform)
  find_program(EVAL_BASH bash REQUIRED)
  add_test(NAME interpreter/eval_cli
           COMMAND ${EVAL_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/eval_cli_test.sh $<TARGET_FILE:scadform>)
  set_tests_properties(interpreter/eval_cli PROPERTIES TIMEOUT 120)
endif()
