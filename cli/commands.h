// The subcommands of the scadform executable. main.cpp only dispatches; each command lives in
// its own file, parses its own arguments and returns the process exit code (0 ok,
// 1 evaluation/geometry error, 2 bad command line or unreadable input).
//
// A subcommand file registers itself with a file-scope
//   static scadform::Command reg("tetra", tetraCommand);
// so adding one touches no other file. argv[0] is then the subcommand name.
#pragma once

#include <string>
#include <vector>

#include "interpreter/interpreter.h"

namespace scadform {

using CommandFn = int (*)(int argc, char** argv);

struct Command {
  Command(const char* name, CommandFn fn);
};

/// The registered subcommand with this name, or nullptr.
CommandFn findCommand(const char* name);

/// `scadform FILE.scad -o OUT ...`: the OpenSCAD-compatible render/export mode
/// (cli/render_command.cpp), used when argv[1] is not a subcommand.
int renderCommand(int argc, char** argv);

/// The assignments of parameter set `set` of an OpenSCAD customizer file (`-p FILE -P SET`),
/// as -D "name=value" strings appended to `defines`. False with a message naming the file
/// (and line) when it cannot be read, is not valid JSON, or has no such set.
bool parameterSetDefines(const std::string& path, const std::string& set,
                         std::vector<std::string>& defines, std::string& error);

/// What the render command passes to the exporter besides the tree: the main .scad file
/// (relative import()/surface() paths resolve against its folder) and the interpreter's
/// stage times for --summary.
struct GeometryExportContext {
  std::string mainFile;
  double parseSeconds = 0, evaluateSeconds = 0;
};

/// Geometry export (STL/OFF/OBJ, --summary) is provided by cli/export_geometry.cpp once csg/
/// exists; it registers itself like a subcommand, so the render mode works without it.
/// Returns the exit code; writes `outPath` ("-" = stdout) via a temporary and a rename.
using GeometryExporter = int (*)(const scad::Node& root, const std::string& outPath,
                                 const std::string& format, bool summary,
                                 const GeometryExportContext& context);
struct GeometryExporterRegistration {
  explicit GeometryExporterRegistration(GeometryExporter fn);
};
/// The registered exporter, or nullptr when the executable was built without csg/.
GeometryExporter geometryExporter();

}  // namespace scadform
