// scadform: dispatch to a subcommand; the OpenSCAD-compatible mode is the default.
#include <cstring>
#include <map>
#include <string>

#include "commands.h"

namespace scadform {
namespace {
std::map<std::string, CommandFn>& registry() {
  static std::map<std::string, CommandFn> commands;
  return commands;
}
}  // namespace

Command::Command(const char* name, CommandFn fn) { registry()[name] = fn; }

namespace {
GeometryExporter& exporterSlot() {
  static GeometryExporter exporter = nullptr;
  return exporter;
}
}  // namespace

GeometryExporterRegistration::GeometryExporterRegistration(GeometryExporter fn) {
  exporterSlot() = fn;
}
GeometryExporter geometryExporter() { return exporterSlot(); }

CommandFn findCommand(const char* name) {
  auto it = registry().find(name);
  return it == registry().end() ? nullptr : it->second;
}
}  // namespace scadform

int main(int argc, char** argv) {
  if (argc > 1) {
    if (scadform::CommandFn fn = scadform::findCommand(argv[1])) return fn(argc - 1, argv + 1);
  }
  return scadform::renderCommand(argc, argv);
}
