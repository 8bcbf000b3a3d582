# The layering is enforced by the build: a target sees only the public headers of what it
# links. Two probes, built on demand by the tests below (EXCLUDE_FROM_ALL keeps them out of
# the normal build):
# - backwards_include_probe links scad_grammar only and includes the interpreter's header:
#   it must not compile;
# - forward_include_probe links scad_grammar only and includes grammar's own header: it must
#   compile, so the negative test cannot pass for the wrong reason (a broken grammar or build).
add_library(backwards_include_probe OBJECT EXCLUDE_FROM_ALL backwards_include.cpp)
target_link_libraries(backwards_include_probe PRIVATE scad_grammar)
add_library(forward_include_probe OBJECT EXCLUDE_FROM_ALL forward_include.cpp)
target_link_libraries(forward_include_probe PRIVATE scad_grammar)

set(probe_build ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target)
add_test(NAME backwards_include_fails COMMAND ${probe_build} backwards_include_probe)
set_tests_properties(backwards_include_fails PROPERTIES WILL_FAIL TRUE)
# The same build, passing only if the compiler's complaint is the missing header.
add_test(NAME backwards_include_fails_for_the_header COMMAND ${probe_build} backwards_include_probe)
set_tests_properties(backwards_include_fails_for_the_header PROPERTIES
  PASS_REGULAR_EXPRESSION "interpreter/interpreter\\.h: No such file")
add_test(NAME forward_include_builds COMMAND ${probe_build} forward_include_probe)
# The probes share one build folder; run them one at a time.
set_tests_properties(backwards_include_fails backwards_include_fails_for_the_header
  forward_include_builds PROPERTIES RESOURCE_LOCK build_probes)
