find_package(GTest REQUIRED)
include(GoogleTest)

# Every tests/<area>/ with a CMakeLists.txt adds its own tests.
file(GLOB test_areas LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(SORT test_areas)
foreach(area ${test_areas})
  if(IS_DIRECTORY ${area} AND EXISTS ${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
