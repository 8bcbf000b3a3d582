// Test helpers: temporary folders, file reading and writing, and running `openscad` (the
// oracle) when it is on PATH.
#pragma once

#include <string>
#include <vector>

#include "grammar/grammar.h"

namespace scad::test {

/// The folder of committed test inputs (tests/grammar/data).
std::string dataDir();

/// A fresh temporary folder, removed when the object goes away.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  const std::string& path() const { return path_; }
  /// Writes `text` to path()/name (creating folders) and returns the full path.
  std::string write(const std::string& name, const std::string& text) const;

 private:
  std::string path_;
};

std::string readFile(const std::string& path);
std::vector<std::string> splitLines(const std::string& text);

/// True when an `openscad` executable is on PATH.
bool haveOpenscad();
/// Runs `openscad -o OUT.echo NAME` in `dir` (extra arguments appended) and returns the .echo
/// text.
std::string runOpenscad(const std::string& dir, const std::string& name,
                        const std::string& extraArgs = "");

/// Parses `text` as the main file "test.scad" in the current folder and expects success.
std::shared_ptr<ast::File> parseOk(const std::string& text);
/// The first top-level instantiation's first argument expression of `echo(E);`.
ast::ExprPtr parseExpr(const std::string& expr);

/// Runs `f` with the current folder set to `dir`, restoring it afterwards.
template <class F>
void inDir(const std::string& dir, F f);

void changeDir(const std::string& dir);
std::string currentDir();

template <class F>
void inDir(const std::string& dir, F f) {
  std::string old = currentDir();
  changeDir(dir);
  try {
    f();
  } catch (...) {
    changeDir(old);
    throw;
  }
  changeDir(old);
}

}  // namespace scad::test
