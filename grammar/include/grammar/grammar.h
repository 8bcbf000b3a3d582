// grammar: the OpenSCAD 2021.01 language as an abstract syntax tree, and the parser that builds it.
//
// The AST is immutable once parsed. Nodes are held by shared_ptr because function values made
// by the interpreter (function literals, closures) keep pointers into it for as long as they
// live. Every node carries a Location (bison %locations) so diagnostics can name file and line.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace scad::ast {

/// A span in a source file. `file` is the path as it is to be printed in messages
/// (openscad prints the file name relative to the main file's folder); all nodes from one
/// file share one string. Lines and columns count from 1; columns count bytes, and
/// lastColumn is one past the last character (bison's convention).
struct Location {
  std::shared_ptr<const std::string> file;
  int firstLine = 0, firstColumn = 0, lastLine = 0, lastColumn = 0;
  const std::string& fileName() const;  // "" when there is no file
};

struct Expr;
using ExprPtr = std::shared_ptr<const Expr>;

/// `name = expr` in a scope, a `let`, a `for`, or a call argument (`name` may be empty there).
struct Assignment {
  std::string name;
  ExprPtr expr;  // may be null for a parameter without default
  Location loc;
  /// Evaluator cache, not part of the tree: the interpreter's symbol for `name`, valid while
  /// symOwner is that interpreter's tag (see scad::Evaluator::sym).
  mutable int sym = -1;
  mutable unsigned symOwner = 0;
};
using AssignmentList = std::vector<Assignment>;

enum class ExprKind {
  Undef,       // undef
  Bool,        // true / false                          -> boolValue
  Number,      // 1, 1.5e3                               -> number
  String,      // "..." (escapes already decoded, UTF-8) -> text
  Identifier,  // a, $fn                                 -> text
  Vector,      // [e, e, ...]                            -> operands (elements; may be Lc* nodes)
  Range,       // [a : b] or [a : s : b]                 -> operands {a, b} or {a, s, b}
  Unary,       // op e                                   -> op, operands {e}
  Binary,      // l op r                                 -> op, operands {l, r}
  Ternary,     // c ? a : b                              -> operands {c, a, b}
  Call,        // callee(args)                           -> operands {callee}, args
  Index,       // e[i]                                   -> operands {e, i}
  Member,      // e.x / e.y / e.z                        -> operands {e}, text = "x"|"y"|"z"
  Let,         // let(args) body                         -> args, operands {body}
  Assert,      // assert(args) body                      -> args, operands {body} or {} if none
  Echo,        // echo(args) body                        -> args, operands {body} or {} if none
  FunctionLiteral,  // function(params) body             -> args (parameters), operands {body}
  // List-comprehension elements; they appear only inside a Vector (or nested in each other).
  LcFor,   // for(args) body                         -> args, operands {body}
           //   (the parser gives each LcFor one variable: `for (i = a, j = b) e` is built
           //   as for(i = a) for(j = b) e, as openscad builds and prints it)
  LcForC,  // for(init; cond; next) body             -> args (init), args2 (next),
           //                                           operands {cond, body}
  LcIf,    // if(c) a [else b]                       -> operands {c, a} or {c, a, b}
  LcEach,  // each e                                 -> operands {e}
  LcLet,   // let(args) body                         -> args, operands {body}
};

enum class Op {
  None,
  // unary
  Not,
  Negate,
  Plus,  // never produced by the parser: openscad drops a unary plus (+"a" is "a")
  // binary
  Or,
  And,
  Equal,
  NotEqual,
  Less,
  LessEqual,
  Greater,
  GreaterEqual,
  Add,
  Subtract,
  Multiply,
  Divide,
  Modulo,
  Power,
};

/// The operator as written in OpenSCAD source ("!", "-", "||", "^", ...; "?" for None).
const char* opSymbol(Op op);

/// One expression node. A single node type with a kind tag keeps the parser and the
/// evaluator's switch simple; the comment on ExprKind says which fields each kind uses.
struct Expr {
  ExprKind kind = ExprKind::Undef;
  Op op = Op::None;
  bool boolValue = false;
  double number = 0;
  std::string text;
  std::vector<ExprPtr> operands;
  AssignmentList args;
  AssignmentList args2;
  Location loc;
  /// Parenthesised in the source: `(x)` (kept because some printing depends on it).
  bool parenthesized = false;
  /// Evaluator cache, not part of the tree: the interpreter's symbol for `text`
  /// (identifiers), valid while symOwner is that interpreter's tag (see scad::Evaluator::sym).
  mutable int sym = -1;
  mutable unsigned symOwner = 0;
};

struct Scope;
struct ModuleInstantiation;
using InstantiationPtr = std::shared_ptr<const ModuleInstantiation>;

/// `name(args) child;` or `name(args) { children }`. `if`/`else` is an instantiation with
/// name "if", the condition as its only argument, `scope` the then-branch and `elseScope`
/// the else-branch (null when absent). `for`, `let`, `echo`, `assert`, `intersection_for`,
/// `children` and every builtin or user module are ordinary instantiations by name.
struct ModuleInstantiation {
  std::string name;
  AssignmentList args;
  std::shared_ptr<const Scope> scope;      // children; never null (may be empty)
  std::shared_ptr<const Scope> elseScope;  // only for "if"
  bool isRoot = false;                     // !  modifier
  bool isHighlight = false;                // #  modifier
  bool isBackground = false;               // %  modifier
  // The * modifier removes the instantiation at parse time, as openscad does.
  Location loc;
};

struct FunctionDefinition {
  std::string name;
  AssignmentList params;  // expr = default value or null
  ExprPtr body;
  Location loc;
};

struct ModuleDefinition {
  std::string name;
  AssignmentList params;
  std::shared_ptr<const Scope> body;
  Location loc;
};

/// A block: `{ ... }`, a module body, or a whole file. A bare `{ ... }` inside a scope adds
/// its contents to that scope, as openscad does; so does `{ ... }` inside a child block.
/// Definitions are kept in source order; a later definition of the same name wins.
struct Scope {
  AssignmentList assignments;  // in source order, duplicates kept (the interpreter warns)
  std::vector<std::shared_ptr<const FunctionDefinition>> functions;
  std::vector<std::shared_ptr<const ModuleDefinition>> modules;
  std::vector<InstantiationPtr> children;
};

/// A parsed source file. `include <f>` is substituted by the lexer (its text parsed in place,
/// locations pointing into the included file); `use <f>` is recorded, resolved to a path.
struct File {
  std::string path;  // absolute or as given
  Scope scope;
  std::vector<std::string> uses;           // resolved paths of `use <...>`, in order
  std::vector<std::string> includedFiles;  // resolved paths of files pulled in by include
};

/// A message the parser produced (parse error, or "Can't open include file" warning).
struct ParseMessage {
  enum class Severity { Warning, Error } severity;
  std::string text;  // the full line as openscad prints it, without the trailing newline
};
// Messages, in the order openscad prints them:
//   WARNING: Can't open include file 'NAME'.        (the include is skipped)
//   WARNING: Can't open library 'NAME'.             (the use is not recorded)
//   ERROR: Parser error: Unterminated string in file F, line N     (also comment,
//          include statement, use statement), followed by the syntax error line
//   ERROR: Parser error: syntax error in file F, line N
//   ERROR: Parser error: memory exhausted in file F, line N   (openscad's parser stack
//          holds 20000 states; we stop at the same depth)
// F is the file's path relative to the current folder (as openscad prints it), N the line
// the lexer was on. An unknown escape such as "\q" keeps the q and drops the backslash
// (openscad's lexer also echoes the backslash to stdout; we do not).

struct ParseResult {
  std::shared_ptr<File> file;  // null on a syntax error
  std::vector<ParseMessage> messages;
};

/// Parses `text` as if it were the content of the file at `path` (used for include/use
/// resolution and messages). Reentrant: no global state, several parses may run at once.
/// `libraryPath` is the list of folders searched after the including file's folder
/// (OpenSCAD's OPENSCADPATH, then its built-in library folder).
ParseResult parseText(const std::string& text, const std::string& path,
                      const std::vector<std::string>& libraryPath = {});

/// Reads and parses a file. A missing file is an Error message.
ParseResult parseFile(const std::string& path, const std::vector<std::string>& libraryPath = {});

/// Reads and parses a `use`d library. File names in its locations are relative to `mainDir`,
/// the main file's folder, as openscad prints them (a library found through OPENSCADPATH at
/// /lib/x.scad, used from /work/m.scad, is "../lib/x.scad"); parseFile would name it
/// relative to its own folder ("x.scad").
ParseResult parseLibraryFile(const std::string& path, const std::string& mainDir,
                             const std::vector<std::string>& libraryPath = {});

/// Reads and parses the main file as openscad does: the file's text, then "\n\x03\n" (the
/// marker openscad puts there), then each command-line assignment (`-D a=1`, given here as
/// "a=1") followed by ";\n", so line numbers of errors in -D text match openscad's. A missing
/// file gives "Can't open input file 'PATH'!"; a syntax error appends "Can't parse file
/// 'PATH'!" (PATH as given) after the parser's error lines, as openscad prints for the main
/// file only (parseText/parseFile, used for `use`d libraries, do not add that line).
/// openscad's .echo output shows an empty line after "Can't parse file ...!" and after
/// "Can't open input file ...!"; that line is not in `messages` (the CLI prints it).
ParseResult parseMainFile(const std::string& path,
                          const std::vector<std::string>& commandLineAssignments = {},
                          const std::vector<std::string>& libraryPath = {});

/// The text parseMainFile parses: `text` + "\n\x03\n" + each assignment + ";\n".
std::string mainFileText(const std::string& text,
                         const std::vector<std::string>& commandLineAssignments);

/// Resolves an include/use name as openscad does: relative to `fromDir`, then each library
/// folder in order. Returns "" when not found.
std::string resolveInclude(const std::string& name, const std::string& fromDir,
                           const std::vector<std::string>& libraryPath);

/// The library path from the OPENSCADPATH environment variable (':'-separated, empty parts
/// skipped), then openscad's own folders: $HOME/.local/share/OpenSCAD/libraries and
/// /usr/share/openscad/libraries.
std::vector<std::string> libraryPathFromEnvironment();

}  // namespace scad::ast
