# The scadform executables: argument parsing and nothing else. Each subcommand lives in its
# own file; main.cpp dispatches.
#
# Two executables share the dispatcher: `scadform` (language and geometry: the OpenSCAD-
# compatible render/export mode) and `scadform-tools` (every subcommand). scadform forwards the
# deformation and viewer subcommands to scadform-tools (forward_tools.cpp) so that a plain
# .scad run does not load TetGen, CHOLMOD, BLAS/LAPACK, GLFW and OpenGL at start-up.
set(cli_core main.cpp render_command.cpp export_geometry.cpp parameter_sets.cpp)
set(cli_tools tetra_commands.cpp weights_commands.cpp deform_input.cpp view_command.cpp)

add_library(scadform_cli_core OBJECT ${cli_core})
target_link_libraries(scadform_cli_core PUBLIC scad_interpreter scad_csg)

add_executable(scadform-tools ${cli_tools})
target_link_libraries(scadform-tools PRIVATE scadform_cli_core scad_interpreter scad_csg
                                             scad_deform scad_viewer)

add_executable(scadform forward_tools.cpp)
target_link_libraries(scadform PRIVATE scadform_cli_core scad_interpreter scad_csg)
# Building scadform builds the executable it forwards to.
add_dependencies(scadform scadform-tools)
