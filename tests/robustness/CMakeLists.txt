# Robustness: scadform exits cleanly (0, 1 or 2, no signal, no hang) on the corpus and on
# malformed inputs generated at test time (run.sh).
foreach(kind corpus truncated malformed deep)
  add_test(NAME robustness/${kind}
           COMMAND ${BASH_PROGRAM} ${CMAKE_CURRENT_SOURCE_DIR}/run.sh ${kind} ${SCADFORM_EXECUTABLE}
                   ${CMAKE_SOURCE_DIR}/tests/lang)
  set_tests_properties(robustness/${kind} PROPERTIES TIMEOUT 1500 LABELS robustness)
endforeach()
