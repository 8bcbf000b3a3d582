// dumpCsg: the node tree as openscad 2021.01's `.csg` export prints it.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include "interpreter/interpreter.h"
#include "value.h"

namespace scad {

namespace {

// The .csg dump prints the numbers a module computed as a C++ stream does (6 significant
// digits, "1e+06"), not with the echo formatting.
void appendDumpNumber(std::string& out, double d) {
  if (std::isnan(d)) {
    out += "nan";
    return;
  }
  if (std::isinf(d)) {
    out += d < 0 ? "-inf" : "inf";
    return;
  }
  char buf[64];
  std::snprintf(buf, sizeof buf, "%g", d);
  out += buf;
}

// How a parameter's values print. By default strings are quoted with escapes and numbers
// print as a stream prints them. rawStrings: between quotes as they are (text(); polygon and
// polyhedron lists, which openscad keeps as the values given). echoNumbers: the echo format
// ("1e-7", no "-0"; multmatrix's matrix, polygon and polyhedron lists). compact: vectors
// without spaces (resize).
struct Style {
  bool rawStrings = false, echoNumbers = false, compact = false;
};

void appendParam(std::string& out, const Param& p, const Style& style) {
  switch (p.kind) {
    case Param::Kind::Undef:
      out += "undef";
      break;
    case Param::Kind::Bool:
      out += p.boolean ? "true" : "false";
      break;
    case Param::Kind::Number:
      if (style.echoNumbers)
        appendNumber(out, p.number);
      else
        appendDumpNumber(out, p.number);
      break;
    case Param::Kind::String:
      if (style.rawStrings) {
        out += '"';
        out += p.text;
        out += '"';
      } else {
        appendQuotedString(out, p.text);
      }
      break;
    case Param::Kind::List:
      out += '[';
      for (size_t i = 0; i < p.list.size(); ++i) {
        if (i) out += style.compact ? "," : ", ";
        appendParam(out, p.list[i], style);
      }
      out += ']';
      break;
  }
}

bool readsFile(const std::string& name) {
  return name == "import" || name == "surface" || name == "linear_extrude" ||
         name == "rotate_extrude";
}

// openscad prints an imported file's name relative to the main file's folder. Node locations
// name their file relative to that folder already, so a relative name is joined to the folder
// of the calling file and normalized ("./a" and "lib/../a" print "a"). (builtin_modules
// makes absolute names relative to the calling file's folder; one on another root stays.)
std::string dumpFileName(const Node& n, const std::string& file) {
  namespace fs = std::filesystem;
  if (file.empty() || fs::path(file).is_absolute()) return file;
  fs::path p = (fs::path(n.loc.fileName()).parent_path() / file).lexically_normal();
  std::string s = p.string();
  return s.empty() ? "." : s;
}

// `root`: the node a `!` modifier selected, printed without its own modifier characters.
void dumpNode(std::string& out, const Node& n, int depth, bool root = false) {
  // openscad writes the modifier characters before the indentation.
  if (!root) {
    if (n.isBackground) out += '%';
    if (n.isHighlight) out += '#';
  }
  out.append(size_t(depth), '\t');
  out += n.name;
  out += '(';
  bool givenLists = n.name == "polygon" || n.name == "polyhedron";
  for (size_t i = 0; i < n.params.size(); ++i) {
    if (i) out += ", ";
    const std::string& key = n.params[i].first;
    const Param& value = n.params[i].second;
    if (!key.empty()) {
      out += key;
      out += " = ";
    }
    if ((key == "timestamp" || key == "slices" || key == "convexity") &&
        value.kind == Param::Kind::Number && std::fabs(value.number) < 9e18) {
      // Integers in openscad's nodes (a file's mtime in seconds; counts): printed whole.
      out += std::to_string((long long)value.number);
    } else if (key == "file" && value.kind == Param::Kind::String && readsFile(n.name)) {
      appendQuotedString(out, dumpFileName(n, value.text));
    } else {
      Style style;
      style.compact = n.name == "resize";
      style.rawStrings = n.name == "text" || (givenLists && key != "convexity");
      style.echoNumbers = (givenLists && key != "convexity") || n.name == "multmatrix";
      appendParam(out, value, style);
    }
  }
  out += ')';
  if (n.children.empty()) {
    out += ";\n";
    return;
  }
  out += " {\n";
  for (const auto& c : n.children) dumpNode(out, *c, depth + 1);
  out.append(size_t(depth), '\t');
  out += "}\n";
}

const Node* findRootModifier(const Node& n) {
  if (n.isRoot) return &n;
  for (const auto& c : n.children)
    if (const Node* r = findRootModifier(*c)) return r;
  return nullptr;
}

}  // namespace

std::string dumpCsg(const Node& root) {
  std::string out;
  for (const auto& c : root.children)
    if (const Node* r = findRootModifier(*c)) {
      dumpNode(out, *r, 0, true);
      return out + "\n";
    }
  // openscad ends the export with an empty line (an empty tree is just that line).
  for (const auto& c : root.children) dumpNode(out, *c, 0);
  return out + "\n";
}

}  // namespace scad
