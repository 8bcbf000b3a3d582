// The reporter: severity prefixes and openscad's " in file NAME, line N" suffix.
#include "log.h"

#include <filesystem>

namespace scad {

namespace {

const char* prefix(Severity s) {
  switch (s) {
    case Severity::Echo:
      return "ECHO: ";
    case Severity::Warning:
      return "WARNING: ";
    case Severity::Error:
      return "ERROR: ";
    case Severity::Trace:
      return "TRACE: ";
    case Severity::Deprecated:
      return "DEPRECATED: ";
    case Severity::Plain:
      break;
  }
  return "";
}

}  // namespace

std::string Log::displayName(const std::string& path) const {
  namespace fs = std::filesystem;
  fs::path p(path);
  if (!p.is_absolute()) return path;
  auto it = fileDirs_.find(path);
  const std::string& base = it != fileDirs_.end() ? it->second : mainDir_;
  if (base.empty()) return path;
  // openscad prints the path lexically relative to the folder, with ".." where needed.
  fs::path rel = p.lexically_normal().lexically_relative(fs::path(base).lexically_normal());
  if (rel.empty()) return path;
  return rel.generic_string();
}

std::string Log::locationSuffix(const ast::Location& loc) const {
  if (!loc.file || loc.file->empty()) return std::string();
  return " in file " + displayName(*loc.file) + ", line " + std::to_string(loc.firstLine);
}

void Log::message(Severity s, const std::string& text, const ast::Location* loc) {
  if (s == Severity::Warning) ++warnings_;
  if (s == Severity::Error) ++errors_;
  std::string line = prefix(s);
  line += text;
  if (loc) line += locationSuffix(*loc);
  if (sink_) sink_(s, line);
}

}  // namespace scad
