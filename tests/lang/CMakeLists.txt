# Language conformance corpus (README.md): one golden ctest per corpus file, plus one live test
# that regenerates every expected file with the openscad on PATH.
find_program(BASH_PROGRAM bash REQUIRED)
file(GLOB lang_corpus RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/*.scad)
list(SORT lang_corpus)

if(TARGET scadform)
  set(lang_scadform $<TARGET_FILE:scadform>)
else()
  set(lang_scadform ${CMAKE_BINARY_DIR}/cli/scadform)
endif()

foreach(scad ${lang_corpus})
  add_test(NAME lang/${scad}
           COMMAND ${BASH_PROGRAM} ${CMAKE_CURRENT_SOURCE_DIR}/run_golden.sh ${lang_scadform} ${scad})
  set_tests_properties(lang/${scad} PROPERTIES TIMEOUT 120 LABELS lang)
endforeach()

add_test(NAME lang/live
         COMMAND ${BASH_PROGRAM} ${CMAKE_CURRENT_SOURCE_DIR}/run_live.sh ${lang_scadform} 2)
set_tests_properties(lang/live PROPERTIES TIMEOUT 600 SKIP_RETURN_CODE 77 LABELS "lang;live")

add_test(NAME lang/selftest COMMAND ${BASH_PROGRAM} ${CMAKE_CURRENT_SOURCE_DIR}/selftest.sh)
set_tests_properties(lang/selftest PROPERTIES TIMEOUT 60 LABELS lang)
