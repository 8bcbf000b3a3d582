# Benchmark programs (run by bench/run, never by ctest).
if(TARGET scad_deform)
  add_executable(lbs_bench viewer/lbs_bench.cpp)
  target_link_libraries(lbs_bench PRIVATE scad_deform)
endif()
