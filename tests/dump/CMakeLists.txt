# .csg dump conformance corpus (README.md): one golden ctest per corpus file, a live test that
# regenerates every expected file with the openscad on PATH, and a self-test of the comparison.
find_program(BASH_PROGRAM bash REQUIRED)
file(GLOB dump_corpus RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/*.scad)
list(SORT dump_corpus)

if(TARGET scadform)
  set(dump_scadform $<TARGET_FILE:scadform>)
else()
  set(dump_scadform ${CMAKE_BINARY_DIR}/cli/scadform)
endif()

foreach(scad ${dump_corpus})
  add_test(NAME dump/${scad}
           COMMAND ${BASH_PROGRAM} ${CMAKE_CURRENT_SOURCE_DIR}/run_golden.sh ${dump_scadform} ${scad})
  set_tests_properties(dump/${scad} PROPERTIES TIMEOUT 120 LABELS dump)
endforeach()

add_test(NAME dump/live
         COMMAND ${BASH_PROGRAM} ${CMAKE_CURRENT_SOURCE_DIR}/run_live.sh ${dump_scadform} 2)
set_tests_properties(dump/live PROPERTIES TIMEOUT 600 SKIP_RETURN_CODE 77 LABELS "dump;live")

add_test(NAME dump/selftest COMMAND ${BASH_PROGRAM} ${CMAKE_CURRENT_SOURCE_DIR}/selftest.sh)
set_tests_properties(dump/selftest PROPERTIES TIMEOUT 60 LABELS dump)
