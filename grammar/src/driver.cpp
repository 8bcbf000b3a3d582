#include "driver.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "file_text.h"
#include "nodes.h"

namespace fs = std::filesystem;

namespace scad::grammar {

namespace {

std::string absoluteNormal(const std::string& path) {
  std::error_code ec;
  fs::path p = fs::absolute(fs::path(path), ec);
  if (ec) p = fs::path(path);
  p = p.lexically_normal();
  // "/a/b/" (from "/a/b/." or a trailing slash) would compare as /a/b plus an empty part.
  if (!p.has_filename() && p.has_parent_path() && p != p.root_path()) p = p.parent_path();
  return p.string();
}

}  // namespace

Driver::Driver(const std::string& path, const std::vector<std::string>& libraryPath,
               const std::string& displayDir)
    : path(path), libraryPath(libraryPath) {
  file = std::make_shared<ast::File>();
  file->path = path;
  SourceFrame main;
  main.absPath = absoluteNormal(path.empty() ? std::string("unnamed.scad") : path);
  main.dir = fs::path(main.absPath).parent_path().string();
  mainDir = displayDir.empty() ? main.dir : absoluteNormal(displayDir);
  main.displayName = std::make_shared<const std::string>(
      path.empty() ? std::string() : displayNameFor(main.absPath));
  frames.push_back(std::move(main));
  // The file's own scope is a member of File; the stack holds it through an aliasing pointer.
  scopes.push_back(std::shared_ptr<ast::Scope>(file, &file->scope));
}

Driver::~Driver() = default;

std::string Driver::displayNameFor(const std::string& absPath) const {
  fs::path rel = fs::path(absPath).lexically_relative(mainDir);
  if (rel.empty()) return absPath;
  return rel.string();
}

std::string Driver::errorName(const std::string& absPath) const {
  std::error_code ec;
  fs::path cwd = fs::current_path(ec);
  if (ec) return absPath;
  fs::path rel = fs::path(absPath).lexically_relative(cwd);
  if (rel.empty()) return absPath;
  return rel.string();
}

ast::Location Driver::here() const {
  const SourceFrame& f = frames.back();
  ast::Location loc;
  loc.file = f.displayName;
  loc.firstLine = loc.lastLine = f.line;
  loc.firstColumn = loc.lastColumn = f.column;
  return loc;
}

ast::Location Driver::advance(const char* text, size_t len) {
  SourceFrame& f = frames.back();
  ast::Location loc;
  loc.file = f.displayName;
  loc.firstLine = f.line;
  loc.firstColumn = f.column;
  tokenErrorLine = f.errorLine;
  for (size_t i = 0; i < len; ++i) {
    if (text[i] == '\n') {
      ++f.line;
      ++f.errorLine;
      f.column = 1;
    } else {
      ++f.column;
    }
  }
  loc.lastLine = f.line;
  loc.lastColumn = f.column;
  return loc;
}

void Driver::countCarriageReturns(const char* text, size_t len) {
  SourceFrame& f = frames.back();
  for (size_t i = 0; i < len; ++i) {
    if (text[i] == '\r') {
      ++f.line;
      f.column = 1;
    }
  }
}

bool Driver::pushInclude(const std::string& name) {
  std::string resolved = ast::resolveInclude(name, frame().dir, libraryPath);
  bool open = false;
  for (size_t i = 1; i < frames.size(); ++i) open = open || frames[i].absPath == resolved;
  std::string text;
  // An included file already being read is refused (openscad's guard against include
  // recursion; the main file itself is not on that list, so it can be included once).
  if (resolved.empty() || open || !readFileText(resolved, text)) {
    messages.push_back(
        {ast::ParseMessage::Severity::Warning, "WARNING: Can't open include file '" + name + "'."});
    return false;
  }
  file->includedFiles.push_back(resolved);
  SourceFrame f;
  f.absPath = resolved;
  f.dir = fs::path(resolved).parent_path().string();
  f.displayName = std::make_shared<const std::string>(displayNameFor(resolved));
  frames.push_back(std::move(f));
  frames.back().buffer = scanText(text);  // becomes the current buffer
  return true;
}

bool Driver::popInclude() {
  if (frames.size() <= 1) return false;
  deleteBuffer(frames.back().buffer);
  frames.pop_back();
  switchTo(frames.back().buffer);
  return true;
}

std::string Driver::resolveUse(const std::string& name) {
  std::string resolved = ast::resolveInclude(name, frame().dir, libraryPath);
  if (resolved.empty()) {
    messages.push_back(
        {ast::ParseMessage::Severity::Warning, "WARNING: Can't open library '" + name + "'."});
  }
  return resolved;
}

void Driver::lexerError(const std::string& what, int line) {
  messages.push_back({ast::ParseMessage::Severity::Error,
                      "ERROR: Parser error: " + what + " in file " + errorName(frame().absPath) +
                          ", line " + std::to_string(line)});
  failed = true;
}

void Driver::syntaxError(const ast::Location&) {
  // openscad reports the line the lexer is on (newlines only), where the offending token ends.
  messages.push_back({ast::ParseMessage::Severity::Error,
                      "ERROR: Parser error: syntax error in file " + errorName(frame().absPath) +
                          ", line " + std::to_string(frame().errorLine)});
  failed = true;
}

void Driver::stackExhausted() {
  messages.push_back(
      {ast::ParseMessage::Severity::Error, "ERROR: Parser error: memory exhausted in file " +
                                               errorName(frame().absPath) + ", line " +
                                               std::to_string(frame().errorLine)});
  failed = true;
}

}  // namespace scad::grammar
