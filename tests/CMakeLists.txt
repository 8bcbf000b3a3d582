find_package(GTest REQUIRED)
include(GoogleTest)
find_program(BASH_PROGRAM bash REQUIRED)

# The scadform executable the script tests run: the target's file when cli/ defines it, else
# where the build puts it.
if(TARGET scadform)
  set(SCADFORM_EXECUTABLE $<TARGET_FILE:scadform>)
else()
  set(SCADFORM_EXECUTABLE ${CMAKE_BINARY_DIR}/cli/scadform)
endif()

# scadform_corpus_tests(AREA): the tests of the conformance corpus in the calling folder
# (tests/lang, tests/dump; their README.md): AREA/X.scad runs run_golden.sh on one corpus file,
# AREA/live reruns every entry with the openscad on PATH (run_live.sh, skipped without one),
# AREA/selftest checks the comparison itself (selftest.sh).
function(scadform_corpus_tests area)
  set(dir ${CMAKE_CURRENT_SOURCE_DIR})
  file(GLOB corpus RELATIVE ${dir} CONFIGURE_DEPENDS ${dir}/*.scad)
  list(SORT corpus)
  foreach(scad ${corpus})
    add_test(NAME ${area}/${scad}
             COMMAND ${BASH_PROGRAM} ${dir}/run_golden.sh ${SCADFORM_EXECUTABLE} ${scad})
    set_tests_properties(${area}/${scad} PROPERTIES TIMEOUT 120 LABELS ${area})
  endforeach()
  add_test(NAME ${area}/live COMMAND ${BASH_PROGRAM} ${dir}/run_live.sh ${SCADFORM_EXECUTABLE} 2)
  set_tests_properties(${area}/live PROPERTIES TIMEOUT 600 SKIP_RETURN_CODE 77
                                               LABELS "${area};live")
  add_test(NAME ${area}/selftest COMMAND ${BASH_PROGRAM} ${dir}/selftest.sh)
  set_tests_properties(${area}/selftest PROPERTIES TIMEOUT 60 LABELS ${area})
endfunction()

# Every tests/<area>/ with a CMakeLists.txt adds its own tests.
file(GLOB test_areas LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(SORT test_areas)
foreach(area ${test_areas})
  if(IS_DIRECTORY ${area} AND EXISTS ${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
