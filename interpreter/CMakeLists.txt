# scad_values: values, their operations, number formatting, builtin functions, the reporter.
# scad_interpreter: the evaluator, builtin modules, the node tree and its dump.
# Two targets so each part can be built and unit-tested on its own.
file(GLOB value_sources CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/src/value*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/format*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/builtin_functions*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/print_expr*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/log*.cpp)
file(GLOB all_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
set(eval_sources ${all_sources})
if(value_sources)
  list(REMOVE_ITEM eval_sources ${value_sources})
endif()

add_library(scad_values STATIC ${value_sources})
target_include_directories(scad_values
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(scad_values PUBLIC scad_grammar PRIVATE double-conversion)

add_library(scad_interpreter STATIC ${eval_sources})
target_include_directories(scad_interpreter
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(scad_interpreter PUBLIC scad_grammar scad_values)
