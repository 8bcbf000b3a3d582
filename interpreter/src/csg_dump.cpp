// dumpCsg: the node tree as openscad 2021.01's `.csg` export prints it.
#include <cmath>
#include <cstdio>
#include <string>

#include "interpreter/interpreter.h"
#include "value.h"

namespace scad {

namespace {

// The .csg dump prints numbers as a C++ stream does (6 significant digits, "1e+09"), not
// with the echo formatting.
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

void appendParam(std::string& out, const Param& p, bool compact) {
  switch (p.kind) {
    case Param::Kind::Undef:
      out += "undef";
      break;
    case Param::Kind::Bool:
      out += p.boolean ? "true" : "false";
      break;
    case Param::Kind::Number:
      appendDumpNumber(out, p.number);
      break;
    case Param::Kind::String:
      appendQuotedString(out, p.text);
      break;
    case Param::Kind::List:
      out += '[';
      for (size_t i = 0; i < p.list.size(); ++i) {
        if (i) out += compact ? "," : ", ";
        appendParam(out, p.list[i], compact);
      }
      out += ']';
      break;
  }
}

void dumpNode(std::string& out, const Node& n, int depth) {
  out.append(size_t(depth), '\t');
  if (n.isRoot) out += '!';
  if (n.isBackground) out += '%';
  if (n.isHighlight) out += '#';
  out += n.name;
  out += '(';
  // openscad prints resize's vectors without spaces.
  bool compact = n.name == "resize";
  for (size_t i = 0; i < n.params.size(); ++i) {
    if (i) out += ", ";
    if (!n.params[i].first.empty()) {
      out += n.params[i].first;
      out += " = ";
    }
    appendParam(out, n.params[i].second, compact && n.params[i].first != "convexity");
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
      dumpNode(out, *r, 0);
      return out + "\n";
    }
  // openscad ends the export with an empty line (an empty tree is just that line).
  for (const auto& c : root.children) dumpNode(out, *c, 0);
  return out + "\n";
}

}  // namespace scad
