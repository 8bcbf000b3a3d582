// The public entry points of the grammar library.
#include "grammar/grammar.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "driver.h"
#include "file_text.h"
#include "nodes.h"

namespace fs = std::filesystem;

namespace scad::grammar {

bool readFileText(const std::string& path, std::string& text) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) return false;
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) return false;
  text = ss.str();
  return true;
}

PendingReleases& pendingReleases() {
  thread_local PendingReleases pending;
  return pending;
}

}  // namespace scad::grammar

namespace scad::ast {

const std::string& Location::fileName() const {
  static const std::string empty;
  return file ? *file : empty;
}

namespace {

ParseResult parseWith(const std::string& text, const std::string& path,
                      const std::vector<std::string>& libraryPath, const std::string& displayDir) {
  grammar::Driver driver(path, libraryPath, displayDir);
  driver.run(text);
  ParseResult result;
  if (!driver.failed) result.file = driver.file;
  result.messages = std::move(driver.messages);
  return result;
}

/// The result for a file that cannot be read: openscad's message, no AST.
ParseResult unreadable(const std::string& path) {
  ParseResult result;
  result.messages.push_back(
      {ParseMessage::Severity::Error, "Can't open input file '" + path + "'!"});
  return result;
}

}  // namespace

ParseResult parseText(const std::string& text, const std::string& path,
                      const std::vector<std::string>& libraryPath) {
  return parseWith(text, path, libraryPath, "");
}

ParseResult parseLibraryFile(const std::string& path, const std::string& mainDir,
                             const std::vector<std::string>& libraryPath) {
  std::string text;
  if (!grammar::readFileText(path, text)) return unreadable(path);
  return parseWith(text, path, libraryPath, mainDir.empty() ? std::string(".") : mainDir);
}

ParseResult parseFile(const std::string& path, const std::vector<std::string>& libraryPath) {
  std::string text;
  if (!grammar::readFileText(path, text)) return unreadable(path);
  return parseText(text, path, libraryPath);
}

ParseResult parseMainFile(const std::string& path,
                          const std::vector<std::string>& commandLineAssignments,
                          const std::vector<std::string>& libraryPath) {
  std::string text;
  if (!grammar::readFileText(path, text)) return unreadable(path);
  ParseResult result = parseText(mainFileText(text, commandLineAssignments), path, libraryPath);
  if (!result.file) {
    result.messages.push_back({ParseMessage::Severity::Error, "Can't parse file '" + path + "'!"});
  }
  return result;
}

std::string mainFileText(const std::string& text,
                         const std::vector<std::string>& commandLineAssignments) {
  std::string all = text;
  all += "\n\x03\n";
  for (const auto& a : commandLineAssignments) {
    all += a;
    all += ";\n";
  }
  return all;
}

std::string resolveInclude(const std::string& name, const std::string& fromDir,
                           const std::vector<std::string>& libraryPath) {
  std::error_code ec;
  auto usable = [&](const fs::path& p) { return fs::is_regular_file(p, ec); };
  auto normal = [](const fs::path& p) {
    std::error_code e;
    fs::path a = fs::absolute(p, e);
    return (e ? p : a).lexically_normal().string();
  };
  fs::path n(name);
  if (n.is_absolute()) return usable(n) ? normal(n) : std::string();
  fs::path local = fs::path(fromDir) / n;
  if (usable(local)) return normal(local);
  for (const auto& dir : libraryPath) {
    fs::path p = fs::path(dir) / n;
    if (usable(p)) return normal(p);
  }
  return {};
}

std::vector<std::string> libraryPathFromEnvironment() {
  std::vector<std::string> dirs;
  if (const char* env = std::getenv("OPENSCADPATH")) {
    std::string s(env);
    size_t start = 0;
    while (start <= s.size()) {
      size_t end = s.find(':', start);
      if (end == std::string::npos) end = s.size();
      if (end > start) dirs.push_back(s.substr(start, end - start));
      start = end + 1;
    }
  }
  // openscad's own library folders follow: the user's, then the installed one.
  if (const char* home = std::getenv("HOME")) {
    dirs.push_back(std::string(home) + "/.local/share/OpenSCAD/libraries");
  }
  dirs.push_back("/usr/share/openscad/libraries");
  return dirs;
}

const char* opSymbol(Op op) {
  switch (op) {
    case Op::Not:
      return "!";
    case Op::Negate:
      return "-";
    case Op::Plus:
      return "+";
    case Op::Or:
      return "||";
    case Op::And:
      return "&&";
    case Op::Equal:
      return "==";
    case Op::NotEqual:
      return "!=";
    case Op::Less:
      return "<";
    case Op::LessEqual:
      return "<=";
    case Op::Greater:
      return ">";
    case Op::GreaterEqual:
      return ">=";
    case Op::Add:
      return "+";
    case Op::Subtract:
      return "-";
    case Op::Multiply:
      return "*";
    case Op::Divide:
      return "/";
    case Op::Modulo:
      return "%";
    case Op::Power:
      return "^";
    case Op::None:
      break;
  }
  return "?";
}

}  // namespace scad::ast
