// The subcommands of the scadform executable. main.cpp only dispatches; each command parses
// its own arguments and returns the process exit code (0 ok, 1 evaluation/geometry error,
// 2 bad command line or unreadable input).
#pragma once

namespace scadform {

/// `scadform FILE.scad -o OUT ...`: the OpenSCAD-compatible render/export mode.
int renderCommand(int argc, char** argv);

// Deformation subcommands; argv[0] is the subcommand name.
int voxelizeCommand(int argc, char** argv);  // cli/tetra_commands.cpp
int tetraCommand(int argc, char** argv);     // cli/tetra_commands.cpp
int weightsCommand(int argc, char** argv);   // cli/weights_commands.cpp
int deformCommand(int argc, char** argv);    // cli/weights_commands.cpp

// The interactive viewer (cli/view_command.cpp).
int viewCommand(int argc, char** argv);

}  // namespace scadform
