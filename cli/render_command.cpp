// `scadform FILE.scad -o OUT [-o OUT2 ...] [-D name=value ...] [-q] [--export-format FMT]`:
// the OpenSCAD-compatible render/export mode.
//
// As openscad 2021.01 does: when an output is `.echo`, every message goes into that file and
// nothing to stderr; otherwise ECHO/WARNING/... lines go to stderr (-q keeps only errors).
// Each output is written to a temporary next to it and renamed, so a failed run leaves no
// partial file.
#include <malloc.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "commands.h"

namespace scadform {
namespace {

const char* kUsage =
    "Usage: scadform FILE.scad -o OUT [-o OUT2 ...] [-D name=value ...] [-p FILE.json -P SET] "
    "[-q]\n"
    "                [--export-format echo|csg|asciistl|binstl|stl|off|obj] [--summary]\n"
    "       scadform voxelize|tetra|weights|deform|view ...   (see README.md)\n";

int usageError(const std::string& message) {
  std::cerr << "scadform: " << message << "\n" << kUsage;
  return 2;
}

std::string extensionOf(const std::string& path) {
  size_t slash = path.find_last_of('/');
  size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string ext = path.substr(dot + 1);
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

/// Writes `data` to `path` ("-" = stdout) through a temporary and a rename.
bool writeOutput(const std::string& path, const std::string& data) {
  if (path == "-") {
    std::cout << data;
    std::cout.flush();
    return bool(std::cout);
  }
  std::string tmp = path + ".tmp" + std::to_string(getpid());
  {
    std::ofstream out(tmp, std::ios::binary);
    if (!out) {
      std::cerr << "scadform: cannot write '" << path << "'\n";
      return false;
    }
    out << data;
    out.close();
    if (!out) {
      std::remove(tmp.c_str());
      std::cerr << "scadform: cannot write '" << path << "'\n";
      return false;
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    std::cerr << "scadform: cannot write '" << path << "'\n";
    return false;
  }
  return true;
}

}  // namespace

int renderCommand(int argc, char** argv) {
  // Keep freed memory in the heap instead of returning big blocks to the kernel: growing
  // lists would otherwise fault in fresh pages on every reallocation (costly on VMs).
  mallopt(M_MMAP_THRESHOLD, 256 << 20);
  mallopt(M_TRIM_THRESHOLD, 512 << 20);
  mallopt(M_TOP_PAD, 64 << 20);
  std::vector<std::string> outputs;
  scad::RunOptions options;
  std::string exportFormat;
  bool quiet = false, summary = false;
  std::string paramFile, paramSet;  // -p FILE -P SET (customizer parameter sets)
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    auto value = [&](const char* opt) -> const char* {
      if (i + 1 >= argc) return nullptr;
      (void)opt;
      return argv[++i];
    };
    if (a == "-o" || a == "--o") {
      const char* v = value("-o");
      if (!v) return usageError("option '-o' needs a file name");
      outputs.push_back(v);
    } else if (a.rfind("-o", 0) == 0 && a.size() > 2 && a[2] != '-') {
      outputs.push_back(a.substr(2));
    } else if (a == "-D" || a == "--D") {
      const char* v = value("-D");
      if (!v) return usageError("option '-D' needs name=value");
      options.defines.push_back(v);
    } else if (a.rfind("-D", 0) == 0 && a.size() > 2) {
      options.defines.push_back(a.substr(2));
    } else if (a == "-p" || a == "-P") {
      const char* v = value(a.c_str());
      if (!v)
        return usageError("option '" + a + "' needs " + (a == "-p" ? "a file" : "a set name"));
      (a == "-p" ? paramFile : paramSet) = v;
    } else if (a == "--export-format") {
      const char* v = value("--export-format");
      if (!v) return usageError("option '--export-format' needs a format");
      exportFormat = v;
    } else if (a.rfind("--export-format=", 0) == 0) {
      exportFormat = a.substr(16);
    } else if (a == "-q" || a == "--quiet") {
      quiet = true;
    } else if (a == "--summary") {
      summary = true;
    } else if (a == "-h" || a == "--help") {
      std::cout << kUsage;
      return 0;
    } else if (a.size() > 1 && a[0] == '-') {
      return usageError("unrecognised option '" + a + "'");
    } else if (options.file.empty()) {
      options.file = a;
    } else {
      return usageError("only one input file may be given ('" + options.file + "' and '" + a +
                        "')");
    }
  }
  if (options.file.empty()) return usageError("no input file");
  if (paramFile.empty() != paramSet.empty()) return usageError("-p FILE and -P SET go together");
  if (!paramFile.empty()) {
    // The set's values come before the command line's -D, which may override them.
    std::vector<std::string> defines;
    std::string error;
    if (!parameterSetDefines(paramFile, paramSet, defines, error)) {
      std::cerr << "scadform: " << error << "\n";
      return 2;
    }
    defines.insert(defines.end(), options.defines.begin(), options.defines.end());
    options.defines = std::move(defines);
  }
  if (outputs.empty()) return usageError("no output file given (use -o OUT)");

  struct Output {
    std::string path, format;
  };
  std::vector<Output> outs;
  bool anyEcho = false;
  for (const std::string& o : outputs) {
    std::string fmt = !exportFormat.empty() ? exportFormat : o == "-" ? "echo" : extensionOf(o);
    if (fmt.empty())
      return usageError("cannot tell the format of '" + o + "' (use --export-format)");
    if (fmt == "echo") anyEcho = true;
    outs.push_back({o, fmt});
  }
  for (const Output& o : outs) {
    if (o.format == "echo" || o.format == "csg") continue;
    static const char* geometry[] = {"stl", "asciistl", "binstl", "off", "obj"};
    bool known = false;
    for (const char* g : geometry)
      if (o.format == g) known = true;
    if (!known) return usageError("unknown export format '" + o.format + "'");
    if (!geometryExporter())
      return usageError("export format '" + o.format + "' is not implemented in this build");
  }

  std::string echoText;
  auto sink = [&](scad::Severity s, const std::string& line) {
    if (anyEcho) {
      echoText += line;
      echoText += '\n';
      return;
    }
    if (quiet && s != scad::Severity::Error && s != scad::Severity::Plain) return;
    std::cerr << line << '\n';
  };
  scad::RunResult result = scad::run(options, sink);
  if (!result.parsed) {
    // openscad's echo file after a parse error ends with an empty line.
    if (anyEcho && !echoText.empty()) echoText += '\n';
    for (const Output& o : outs)
      if (o.format == "echo" && !writeOutput(o.path, echoText)) return 2;
    return result.exitCode ? result.exitCode : 1;
  }

  int rc = result.exitCode;
  GeometryExportContext context;
  context.mainFile = options.file;
  context.parseSeconds = result.parseSeconds;
  context.evaluateSeconds = result.evaluateSeconds;
  for (const Output& o : outs) {
    if (o.format == "echo") {
      if (!writeOutput(o.path, echoText)) return 2;
    } else if (o.format == "csg") {
      if (!writeOutput(o.path, scad::dumpCsg(*result.root))) return 2;
    } else {
      int r = geometryExporter()(*result.root, o.path, o.format, summary, context);
      if (r != 0 && rc == 0) rc = r;
    }
  }
  return rc;
}

}  // namespace scadform
