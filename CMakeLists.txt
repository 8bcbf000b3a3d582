cmake_minimum_required(VERSION 3.20)
project(scadform LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# ccache with paths relative to the source tree, so a fresh clone in another folder (CI) hits
# the cache that an earlier build on the same machine filled.
find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(launcher ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${CMAKE_SOURCE_DIR} CCACHE_NOHASHDIR=1
               CCACHE_SLOPPINESS=include_file_mtime,include_file_ctime ${CCACHE_PROGRAM})
  set(CMAKE_C_COMPILER_LAUNCHER ${launcher})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${launcher})
endif()

add_compile_options(-Wall -Wextra)

enable_testing()

# Where tests find ../shared (the homework data); tests skip cleanly when it is absent.
get_filename_component(SCADFORM_SHARED_DIR "${CMAKE_SOURCE_DIR}/../shared" ABSOLUTE)

# Libraries in dependency order: each folder is one static library with one public header
# under <folder>/include/<folder>/, and links only what DESIGN.md's table allows, so an
# include of a later stage fails to compile (tests/build checks that).
foreach(dir grammar interpreter csg deform viewer cli)
  if(EXISTS ${CMAKE_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

add_subdirectory(tests)
if(EXISTS ${CMAKE_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
