# Robustness: scadform exits cleanly (0, 1 or 2, no signal, no hang) on the corpus and on
# malformed inputs generated at test time (run.sh).
find_program(BASH_PROGRAM bash REQUIRED)
if(TARGET scadform)
  set(robust_scadform $<TARGET_FILE:scadform>)
else()
  set(robust_scadform ${CMAKE_BINARY_DIR}/cli/scadform)
endif()
foreach(kind corpus truncated malformed deep)
  add_test(NAME robustness/${kind}
           COMMAND ${BASH_PROGRAM} ${CMAKE_CURRENT_SOURCE_DIR}/run.sh ${kind} ${robust_scadform}
                   ${CMAKE_SOURCE_DIR}/tests/lang)
  set_tests_properties(robustness/${kind} PROPERTIES TIMEOUT 1500 LABELS robustness)
endforeach()
