// OpenSCAD's customizer parameter files (`-p params.json -P set`): a JSON object
//   { "parameterSets": { "set": { "name": "value", ... }, ... }, "fileFormatVersion": "1" }
// whose chosen set becomes -D assignments, applied after the file's own assignments as
// openscad's customizer does for top-level parameters.
#include <cctype>
#include <cstdlib>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "commands.h"

namespace scadform {
namespace {

/// Just enough JSON for parameter files: objects, arrays, strings, numbers, literals. Values
/// other than objects are kept as their source text (strings decoded).
struct Json {
  enum class Kind { Object, String, Other } kind = Kind::Other;
  std::string text;  // decoded string, or the raw text of a number/literal/array
  std::vector<std::pair<std::string, std::unique_ptr<Json>>> members;
};

class Parser {
 public:
  explicit Parser(const std::string& s) : s_(s) {}
  bool parse(Json& out, std::string& error) {
    if (!value(out, error)) return false;
    skip();
    if (i_ != s_.size()) return fail("unexpected text after the JSON value", error);
    return true;
  }

 private:
  bool fail(const std::string& what, std::string& error) {
    int line = 1;
    for (size_t k = 0; k < i_ && k < s_.size(); ++k) line += s_[k] == '\n';
    error = "line " + std::to_string(line) + ": " + what;
    return false;
  }
  void skip() {
    while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
  }
  bool string(std::string& out, std::string& error) {
    ++i_;  // opening quote
    while (i_ < s_.size() && s_[i_] != '"') {
      if (s_[i_] == '\\' && i_ + 1 < s_.size()) {
        const char e = s_[++i_];
        switch (e) {
          case 'n':
            out += '\n';
            break;
          case 't':
            out += '\t';
            break;
          case 'r':
            out += '\r';
            break;
          case 'b':
            out += '\b';
            break;
          case 'f':
            out += '\f';
            break;
          case 'u': {
            if (i_ + 4 >= s_.size()) return fail("bad \\u escape", error);
            const unsigned cp = std::strtoul(s_.substr(i_ + 1, 4).c_str(), nullptr, 16);
            i_ += 4;
            if (cp < 0x80) {
              out += char(cp);
            } else if (cp < 0x800) {
              out += char(0xC0 | (cp >> 6));
              out += char(0x80 | (cp & 0x3F));
            } else {
              out += char(0xE0 | (cp >> 12));
              out += char(0x80 | ((cp >> 6) & 0x3F));
              out += char(0x80 | (cp & 0x3F));
            }
            break;
          }
          default:
            out += e;
        }
        ++i_;
      } else {
        out += s_[i_++];
      }
    }
    if (i_ >= s_.size()) return fail("unterminated string", error);
    ++i_;
    return true;
  }
  bool value(Json& out, std::string& error) {
    skip();
    if (i_ >= s_.size()) return fail("unexpected end of file", error);
    const char c = s_[i_];
    if (c == '{') {
      out.kind = Json::Kind::Object;
      ++i_;
      skip();
      if (i_ < s_.size() && s_[i_] == '}') return ++i_, true;
      for (;;) {
        skip();
        if (i_ >= s_.size() || s_[i_] != '"') return fail("expected a member name", error);
        std::string key;
        if (!string(key, error)) return false;
        skip();
        if (i_ >= s_.size() || s_[i_] != ':') return fail("expected ':'", error);
        ++i_;
        auto member = std::make_unique<Json>();
        if (!value(*member, error)) return false;
        out.members.emplace_back(key, std::move(member));
        skip();
        if (i_ < s_.size() && s_[i_] == ',') {
          ++i_;
          continue;
        }
        if (i_ < s_.size() && s_[i_] == '}') return ++i_, true;
        return fail("expected ',' or '}'", error);
      }
    }
    if (c == '"') {
      out.kind = Json::Kind::String;
      return string(out.text, error);
    }
    // A number, literal or array: keep its text (arrays are OpenSCAD vectors already).
    const size_t start = i_;
    int depth = 0;
    while (i_ < s_.size()) {
      const char d = s_[i_];
      if (d == '[') ++depth;
      if (d == ']') {
        if (depth == 0) break;
        --depth;
      }
      if (depth == 0 && (d == ',' || d == '}' || std::isspace(static_cast<unsigned char>(d))))
        break;
      ++i_;
    }
    if (depth != 0) return fail("unterminated array", error);
    out.text = s_.substr(start, i_ - start);
    if (out.text.empty()) return fail("expected a value", error);
    return true;
  }

  const std::string& s_;
  size_t i_ = 0;
};

/// The OpenSCAD expression for a customizer value: numbers, booleans and vectors as they are,
/// anything else as a string literal.
std::string expressionFor(const Json& v) {
  const std::string& t = v.text;
  if (v.kind == Json::Kind::Other) return t;
  char* end = nullptr;
  std::strtod(t.c_str(), &end);
  if (!t.empty() && end == t.c_str() + t.size()) return t;
  if (t == "true" || t == "false" || (!t.empty() && t.front() == '[' && t.back() == ']')) return t;
  std::string quoted = "\"";
  for (char c : t) {
    if (c == '"' || c == '\\') quoted += '\\';
    quoted += c;
  }
  return quoted + "\"";
}

}  // namespace

bool parameterSetDefines(const std::string& path, const std::string& set,
                         std::vector<std::string>& defines, std::string& error) {
  std::ifstream f(path);
  if (!f) {
    error = "cannot read the parameter file '" + path + "'";
    return false;
  }
  std::stringstream text;
  text << f.rdbuf();
  const std::string s = text.str();
  Json root;
  Parser parser(s);
  if (!parser.parse(root, error)) {
    error = path + ": " + error;
    return false;
  }
  const Json* sets = nullptr;
  for (const auto& [k, v] : root.members)
    if (k == "parameterSets" && v->kind == Json::Kind::Object) sets = v.get();
  if (!sets) {
    error = path + ": no \"parameterSets\" object";
    return false;
  }
  for (const auto& [name, values] : sets->members) {
    if (name != set) continue;
    if (values->kind != Json::Kind::Object) {
      error = path + ": parameter set '" + set + "' is not an object";
      return false;
    }
    for (const auto& [param, value] : values->members)
      defines.push_back(param + "=" + expressionFor(*value));
    return true;
  }
  error = path + ": no parameter set named '" + set + "'";
  return false;
}

}  // namespace scadform
