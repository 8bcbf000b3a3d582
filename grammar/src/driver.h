// The state of one parse: the flex scanner, the stack of files being read (include pushes
// one), the stack of scopes being filled, and the messages. One Driver per parse and no
// globals, so parses can run concurrently on several threads.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "grammar/grammar.h"

namespace scad::grammar {

/// One file on the lexer's stack: the main file or an included one.
struct SourceFrame {
  void* buffer = nullptr;                          // YY_BUFFER_STATE of this file's text
  std::shared_ptr<const std::string> displayName;  // as printed in warnings (Location::file)
  std::string absPath;                             // resolved, for messages and nested lookups
  std::string dir;                                 // folder for include/use lookup
  // Where the lexer is in this file. openscad keeps two line counts: node locations count a
  // carriage return in whitespace as a line break too (so CRLF counts twice), while parser
  // error messages count only newlines (flex's yylineno).
  int line = 1, column = 1;
  int errorLine = 1;
};

class Driver {
 public:
  /// `displayDir`: the folder file names in locations are relative to ("" = the folder of
  /// `path`; openscad names every file relative to the main file's folder).
  Driver(const std::string& path, const std::vector<std::string>& libraryPath,
         const std::string& displayDir = "");
  ~Driver();
  Driver(const Driver&) = delete;
  Driver& operator=(const Driver&) = delete;

  /// Runs the parser over `text` (the main file's content). Fills result.
  void run(const std::string& text);

  // Used by the lexer.
  void* scanner = nullptr;
  std::vector<SourceFrame> frames;  // back() is the file being read
  SourceFrame& frame() { return frames.back(); }
  /// Starts reading an included file; returns false (after the warning) when not found.
  bool pushInclude(const std::string& name);
  /// At the end of a buffer: returns to the including file; false at the end of the main file.
  bool popInclude();
  /// Records `use <name>`; returns the resolved path or "" (after the warning).
  std::string resolveUse(const std::string& name);
  /// A lexer-level error ("Unterminated string", ...). The parse fails.
  void lexerError(const std::string& what, int line);
  /// Advances the current position over `text` and returns the token's span.
  ast::Location advance(const char* text, size_t len);
  ast::Location here() const;
  /// Moves the current position back to the start of `loc`, the text matched last (after
  /// yyless(0)).
  void rewindTo(const ast::Location& loc) {
    frame().line = loc.firstLine;
    frame().column = loc.firstColumn;
    frame().errorLine = tokenErrorLine;
  }
  /// Whitespace: each carriage return also starts a line for node locations.
  void countCarriageReturns(const char* text, size_t len);
  int tokenErrorLine = 1;    // errorLine where the text matched last began
  ast::Location tokenLoc;    // span of the text matched last
  ast::Location tokenStart;  // where the string or `use` being scanned began
  std::string stringBuffer;  // decoded content of the string being scanned
  std::string includeName;   // name inside include <...> / use <...>

  // Used by the parser.
  void syntaxError(const ast::Location& loc);
  void stackExhausted();
  std::vector<std::shared_ptr<ast::Scope>> scopes;  // back() receives statements
  ast::Scope& scope() { return *scopes.back(); }

  std::string path;  // as given
  std::vector<std::string> libraryPath;
  std::shared_ptr<ast::File> file;
  std::vector<ast::ParseMessage> messages;
  bool failed = false;

 private:
  std::string errorName(const std::string& absPath) const;
  std::string displayNameFor(const std::string& absPath) const;
  /// Creates the flex buffer for `text` (cut at a NUL byte, as openscad reads it) and makes
  /// it current. Defined in lexer.l, where the flex API is visible.
  void* scanText(const std::string& text);
  void deleteBuffer(void* buffer);
  void switchTo(void* buffer);
  std::string mainDir;
};

}  // namespace scad::grammar
