# scad_grammar: the OpenSCAD 2021.01 lexer (flex), parser (bison C++), AST and include/use
# resolution. Depends on nothing else in the project.
find_package(FLEX REQUIRED)
find_package(BISON 3.2 REQUIRED)

set(grammar_gen ${CMAKE_CURRENT_BINARY_DIR}/generated)
file(MAKE_DIRECTORY ${grammar_gen})
BISON_TARGET(scad_parser ${CMAKE_CURRENT_SOURCE_DIR}/src/parser.y ${grammar_gen}/parser.cpp
  DEFINES_FILE ${grammar_gen}/parser.hpp
  COMPILE_FLAGS "-Wall -Wno-yacc")
FLEX_TARGET(scad_lexer ${CMAKE_CURRENT_SOURCE_DIR}/src/lexer.l ${grammar_gen}/lexer.cpp)
ADD_FLEX_BISON_DEPENDENCY(scad_lexer scad_parser)

add_library(scad_grammar STATIC
  src/grammar.cpp
  src/driver.cpp
  ${BISON_scad_parser_OUTPUTS}
  ${FLEX_scad_lexer_OUTPUTS})
target_include_directories(scad_grammar
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src ${grammar_gen})
# flex's generated code has unused parameters and sign comparisons we do not control.
set_source_files_properties(${FLEX_scad_lexer_OUTPUTS} PROPERTIES
  COMPILE_OPTIONS "-Wno-unused-parameter;-Wno-sign-compare;-Wno-unused-function")
