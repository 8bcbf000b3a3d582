// The one reporter for every diagnostic the interpreter prints (ECHO, WARNING, ERROR, TRACE,
// DEPRECATED), with OpenSCAD 2021.01's texts and location suffix.
#pragma once

#include <functional>
#include <map>
#include <set>
#include <string>

#include "interpreter/interpreter.h"

namespace scad {

class Log {
 public:
  using Sink = MessageSink;
  explicit Log(Sink sink) : sink_(std::move(sink)) {}

  /// Emits "<PREFIX>: <text>" (no prefix for Plain). With a location, appends
  /// " in file <name>, line <n>" as openscad does (the file name relative to the main file's
  /// folder, see setMainDirectory).
  void message(Severity s, const std::string& text, const ast::Location* loc = nullptr);
  void warning(const std::string& text, const ast::Location& loc) {
    message(Severity::Warning, text, &loc);
  }
  void warning(const std::string& text) { message(Severity::Warning, text); }
  void echo(const std::string& text) { message(Severity::Echo, text); }

  /// The folder of the main .scad file; locations in files under it print relative to it.
  void setMainDirectory(std::string dir) { mainDir_ = std::move(dir); }
  const std::string& mainDirectory() const { return mainDir_; }
  /// Locations in the file `path` print relative to `dir` instead of the main folder. openscad
  /// prints locations in a `use`d library (and files it includes) relative to that library's
  /// own folder.
  void setFileDirectory(const std::string& path, std::string dir) {
    fileDirs_[path] = std::move(dir);
  }
  /// The file name as messages print it (see above).
  std::string displayName(const std::string& path) const;
  /// " in file NAME, line N" for a location (empty for a location without a file).
  std::string locationSuffix(const ast::Location& loc) const;

  /// True the first time it is called with `key` (messages openscad prints once per run).
  bool firstTime(const std::string& key) { return onceKeys_.insert(key).second; }

  int warningCount() const { return warnings_; }
  int errorCount() const { return errors_; }

 private:
  Sink sink_;
  std::string mainDir_;
  std::map<std::string, std::string> fileDirs_;
  std::set<std::string> onceKeys_;
  int warnings_ = 0, errors_ = 0;
};

}  // namespace scad
