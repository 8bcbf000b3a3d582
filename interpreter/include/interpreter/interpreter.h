// interpreter: evaluates a parsed OpenSCAD program into a CSG node tree, printing ECHO,
// WARNING, ERROR, TRACE and DEPRECATED lines exactly as OpenSCAD 2021.01 does.
//
// The node tree is the result of evaluating module instantiations: every builtin module
// becomes a Node with all its parameters resolved, user modules become "group" nodes, so the
// tree can be dumped as openscad's `.csg` text and turned into geometry by csg/.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "grammar/grammar.h"

namespace scad {

/// A resolved parameter of a node: the value types a node can carry.
struct Param {
  enum class Kind { Undef, Bool, Number, String, List } kind = Kind::Undef;
  bool boolean = false;
  double number = 0;
  std::string text;
  std::vector<Param> list;

  static Param makeNumber(double d) {
    Param p;
    p.kind = Kind::Number;
    p.number = d;
    return p;
  }
  static Param makeBool(bool b) {
    Param p;
    p.kind = Kind::Bool;
    p.boolean = b;
    return p;
  }
  static Param makeString(std::string s) {
    Param p;
    p.kind = Kind::String;
    p.text = std::move(s);
    return p;
  }
  static Param makeList(std::vector<Param> l) {
    Param p;
    p.kind = Kind::List;
    p.list = std::move(l);
    return p;
  }
};

/// One node of the CSG tree. `name` is the word openscad's .csg dump prints ("cube",
/// "group", "multmatrix", "union", "linear_extrude", "color", ...); `params` are in the dump's
/// order, a param with an empty name prints positionally (multmatrix's matrix, color's rgba).
struct Node {
  std::string name;
  std::vector<std::pair<std::string, Param>> params;
  std::vector<std::shared_ptr<Node>> children;
  bool isRoot = false, isHighlight = false, isBackground = false;
  ast::Location loc;

  /// The parameter with this name, or null.
  const Param* param(const std::string& key) const;
};
using NodePtr = std::shared_ptr<Node>;

enum class Severity { Echo, Warning, Error, Trace, Deprecated, Plain };

/// Receives every printed line (without trailing newline) in order.
using MessageSink = std::function<void(Severity, const std::string& line)>;

struct RunOptions {
  std::string file;                      // the main .scad file
  std::vector<std::string> defines;      // -D name=value, in command-line order
  std::vector<std::string> libraryPath;  // include/use search path (after the file's folder)
};

struct RunResult {
  /// openscad's exit code for .echo export: 1 for a parse error or an unreadable main file;
  /// 0 otherwise, even when an ERROR (failed assert, recursion) stopped evaluation.
  int exitCode = 0;
  bool parsed = false;
  /// An ERROR stopped evaluation (the root then has no children, as openscad exports nothing).
  bool evaluationError = false;
  NodePtr root;  // the top-level node (openscad's implicit root group), null on parse error
  /// Wall-clock seconds spent parsing (the main file and its `use`d libraries) and
  /// evaluating the program into `root` (--summary's "parse" and "evaluate").
  double parseSeconds = 0;
  double evaluateSeconds = 0;
};

/// Parses and evaluates `options.file`. Every diagnostic goes to `sink`.
RunResult run(const RunOptions& options, const MessageSink& sink);

/// openscad's `.csg` dump of a node tree (tabs, group() nesting, number formatting).
std::string dumpCsg(const Node& root);

}  // namespace scad
