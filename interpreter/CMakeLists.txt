file(GLOB interpreter_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(scad_interpreter STATIC ${interpreter_sources})
target_include_directories(scad_interpreter
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(scad_interpreter PUBLIC scad_grammar PRIVATE double-conversion)
