# The scadform executable: argument parsing and nothing else. Each subcommand lives in its
# own file; main.cpp dispatches.
file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(scadform ${cli_sources})
target_link_libraries(scadform PRIVATE scad_interpreter)
foreach(lib scad_csg scad_deform scad_viewer)
  if(TARGET ${lib})
    target_link_libraries(scadform PRIVATE ${lib})

  endif()
endforeach()
