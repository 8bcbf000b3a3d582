# Unit tests of the grammar library, linked to scad_grammar only.
find_package(Threads REQUIRED)
add_executable(grammar_tests
  ast_print.cpp
  test_util.cpp
  test_lexer.cpp
  test_statements.cpp
  test_expressions.cpp
  test_include.cpp
  test_locations.cpp
  test_errors.cpp
  test_robustness.cpp)
target_link_libraries(grammar_tests PRIVATE scad_grammar GTest::gtest_main Threads::Threads)
target_compile_definitions(grammar_tests PRIVATE
  GRAMMAR_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
gtest_discover_tests(grammar_tests DISCOVERY_TIMEOUT 30)

# A command-line parse check, used by fuzz_compare.py (a differential test against openscad
# that is run by hand, not by ctest: it takes about a second per input).
add_executable(grammar_parse_check parse_check.cpp)
target_link_libraries(grammar_parse_check PRIVATE scad_grammar)
