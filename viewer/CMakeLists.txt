# scad_viewer: the interactive GLFW/OpenGL 3.3 window with a Dear ImGui panel. Links everything
# before it (csg for .scad models, deform for meshing and weights) — the only library that does.
find_package(PkgConfig REQUIRED)
pkg_check_modules(GLFW3 REQUIRED IMPORTED_TARGET glfw3)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
find_package(OpenGL REQUIRED)
find_package(Threads REQUIRED)

file(GLOB viewer_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(scad_viewer STATIC ${viewer_sources})
target_include_directories(scad_viewer
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src /usr/include/imgui/backends /usr/include/stb)
target_link_libraries(scad_viewer
  PRIVATE scad_csg scad_deform scad_interpreter PkgConfig::IMGUI PkgConfig::GLFW3 OpenGL::GL
          stb Threads::Threads)
