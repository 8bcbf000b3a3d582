// scadform: dispatch to the subcommand; the OpenSCAD-compatible mode is the default.
#include <cstring>

#include "commands.h"

int main(int argc, char** argv) {
  if (argc > 1) {
    const char* sub = argv[1];
#ifdef HAVE_SCAD_DEFORM
    if (!std::strcmp(sub, "voxelize")) return scadform::voxelizeCommand(argc - 1, argv + 1);
    if (!std::strcmp(sub, "tetra")) return scadform::tetraCommand(argc - 1, argv + 1);
    if (!std::strcmp(sub, "weights")) return scadform::weightsCommand(argc - 1, argv + 1);
    if (!std::strcmp(sub, "deform")) return scadform::deformCommand(argc - 1, argv + 1);
#endif
#ifdef HAVE_SCAD_VIEWER
    if (!std::strcmp(sub, "view")) return scadform::viewCommand(argc - 1, argv + 1);
#endif
  }
  return scadform::renderCommand(argc, argv);
}
