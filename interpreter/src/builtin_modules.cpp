// Builtin modules: argument resolution into Nodes whose parameters are those openscad's
// `.csg` dump prints, in its order (transforms become one 4x4 `multmatrix`).
#include <sys/stat.h>

#include <array>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <map>

#include "evaluator.h"

namespace scad {

namespace {

Param toParam(const Value& v) {
  switch (v.type()) {
    case ValueType::Bool:
      return Param::makeBool(v.toBool());
    case ValueType::Number:
      return Param::makeNumber(v.toDouble());
    case ValueType::String:
      return Param::makeString(v.str());
    case ValueType::Vector: {
      std::vector<Param> list;
      for (const Value& x : v.vec()) list.push_back(toParam(x));
      return Param::makeList(std::move(list));
    }
    default:
      return Param();
  }
}

Param vec(std::initializer_list<double> xs) {
  std::vector<Param> list;
  for (double x : xs) list.push_back(Param::makeNumber(x));
  return Param::makeList(std::move(list));
}

// Call arguments matched to a module's parameter names (positional in order, then named).
class Args {
 public:
  Args(const Arguments& args, std::initializer_list<const char*> positional) {
    size_t i = 0;
    std::vector<const char*> names(positional);
    for (const CallArgument& a : args) {
      if (a.name.empty()) {
        if (i < names.size()) values_[names[i]] = a.value;
        ++i;
      } else {
        values_[a.name] = a.value;
      }
    }
  }
  /// As above, with openscad's argument warnings: `positional` are the parameters that may be
  /// given by position, `named` the further ones accepted by name.
  Args(Evaluator& ev, const ast::ModuleInstantiation& inst, const Arguments& args,
       std::initializer_list<const char*> positional, std::initializer_list<const char*> named)
      : Args(args, positional) {
    size_t unnamed = 0;
    std::vector<std::string> supplied;  // parameters given so far (the last value wins)
    auto seen = [&](const std::string& name) {
      for (const std::string& x : supplied)
        if (x == name) return true;
      supplied.push_back(name);
      return false;
    };
    for (const CallArgument& a : args) {
      if (a.name.empty()) {
        if (unnamed < positional.size()) seen(positional.begin()[unnamed]);
        ++unnamed;
        continue;
      }
      if (a.name[0] == '$') continue;
      bool known = false;
      for (const char* p : positional)
        if (a.name == p) known = true;
      for (const char* p : named)
        if (a.name == p) known = true;
      if (!known)
        ev.log().warning("variable " + a.name + " not specified as parameter", inst.loc);
      else if (seen(a.name))
        ev.log().warning("argument " + a.name + " supplied more than once", inst.loc);
    }
    if (unnamed > positional.size())
      ev.log().warning("Too many unnamed arguments supplied", inst.loc);
  }
  const Value* get(const std::string& name) const {
    auto it = values_.find(name);
    return it == values_.end() ? nullptr : &it->second;
  }
  bool has(const std::string& name) const { return get(name) != nullptr; }
  double number(const std::string& name, double dflt) const {
    const Value* v = get(name);
    double d;
    return v && v->getDouble(d) ? d : dflt;
  }
  bool boolean(const std::string& name, bool dflt) const {
    const Value* v = get(name);
    return v && !v->isUndef() ? v->toBool() : dflt;
  }
  /// A flag that only a real bool sets (openscad ignores `center = "yes"`).
  bool flag(const std::string& name) const {
    const Value* v = get(name);
    return v && v->isBool() && v->toBool();
  }

 private:
  std::map<std::string, Value> values_;
};

NodePtr node(const char* name) {
  auto n = std::make_shared<Node>();
  n->name = name;
  return n;
}

void addFragments(Evaluator& ev, Node& n, const ast::ModuleInstantiation* inst = nullptr) {
  auto num = [&](const char* name, double dflt) {
    Value v = ev.dynamicValue(name);
    double d;
    return v.getDouble(d) ? d : dflt;
  };
  // A value that is no number counts 0 (and $fa/$fs are then clamped).
  double fn = num("$fn", 0), fa = num("$fa", 0), fs = num("$fs", 0);
  // openscad checks $fs before $fa.
  if (fs < 0.01) {
    if (inst) ev.log().warning("$fs too small - clamping to 0.010000", inst->loc);
    fs = 0.01;
  }
  if (fa < 0.01) {
    if (inst) ev.log().warning("$fa too small - clamping to 0.010000", inst->loc);
    fa = 0.01;
  }
  n.params.emplace_back("$fn", Param::makeNumber(fn));
  n.params.emplace_back("$fa", Param::makeNumber(fa));
  n.params.emplace_back("$fs", Param::makeNumber(fs));
}

bool allNumbers(const Value& v, size_t n) {
  if (!v.isVector() || v.vec().size() != n) return false;
  double d;
  for (const Value& x : v.vec())
    if (!x.getDouble(d)) return false;
  return true;
}

// The folder that relative file names in a call at `loc` are relative to: the calling file's
// (node locations name files relative to the main file's folder).
std::filesystem::path callerDirectory(Evaluator& ev, const ast::Location& loc) {
  std::filesystem::path dir = std::filesystem::path(loc.fileName()).parent_path();
  if (dir.is_relative()) dir = std::filesystem::path(ev.log().mainDirectory()) / dir;
  return dir.lexically_normal();
}

// A two-element vector: translate, scale and mirror quietly ignore one that holds something
// other than numbers (openscad warns only about other values).
bool isPair(const Value* v) { return v && v->isVector() && v->vec().size() == 2; }

// A file argument as openscad keeps it: a string, or any other defined value as str() prints
// it (import(file = 3) looks for "3"); "" for undef. The name is made relative to the calling
// file's folder through its absolute form ("../here/a" in here/ is "a", an absolute name in a
// folder below is relative too): the same file for the csg library, and the dump prints it
// joined to the calling file's folder, i.e. relative to the main folder, as openscad does.
std::string fileArgument(Evaluator& ev, const ast::Location& loc, const Value* v) {
  if (!v || v->isUndef()) return "";
  std::string name = v->isString() ? v->str() : v->toString();
  if (name.empty()) return name;
  std::filesystem::path dir = callerDirectory(ev, loc);
  std::filesystem::path rel = (dir / name).lexically_normal().lexically_relative(dir);
  return rel.empty() ? name : rel.string();
}

// openscad dumps the modification time of an imported file (whole seconds) as `timestamp`, 0
// when the file cannot be found. A relative name is relative to the folder of the file that
// holds the call; node locations name files relative to the main file's folder.
double fileTimestamp(Evaluator& ev, const ast::Location& loc, const std::string& name) {
  if (name.empty()) return 0;
  namespace fs = std::filesystem;
  fs::path p(name);
  if (p.is_relative()) p = callerDirectory(ev, loc) / p;
  struct stat st;
  if (::stat(p.c_str(), &st) != 0) return 0;
  return double(st.st_mtime);
}

// The convexity of primitives, imports and extrusions: a whole number; anything below 1 (or
// not a number) is the default.
double wholeConvexity(const Value* v, double dflt) {
  double d;
  if (!v || !v->getDouble(d) || !(d >= 1) || d > 2147483647.0) return dflt;
  return std::trunc(d);
}

// The one DEPRECATED line openscad prints per run, without a location, for an extrusion that
// reads a file.
void deprecateFileReading(Evaluator& ev, const char* module) {
  if (!ev.log().firstTime(std::string("file in ") + module)) return;
  ev.log().message(Severity::Deprecated, std::string("Support for reading files in ") + module +
                                             " will be removed in future releases. Use a child "
                                             "import() instead.");
}

bool numbers(const Value& v, size_t n, double* out) {
  if (!v.isVector() || v.vec().size() < n) return false;
  for (size_t i = 0; i < n; ++i)
    if (!v.vec()[i].getDouble(out[i])) return false;
  return true;
}

using Matrix = std::array<std::array<double, 4>, 4>;

Matrix identity() {
  Matrix m{};
  for (int i = 0; i < 4; ++i) m[i][i] = 1;
  return m;
}

Matrix multiply(const Matrix& a, const Matrix& b) {
  Matrix r{};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      for (int k = 0; k < 4; ++k) r[i][j] += a[i][k] * b[k][j];
  return r;
}

NodePtr matrixNode(const Matrix& m) {
  auto n = node("multmatrix");
  std::vector<Param> rows;
  for (const auto& row : m) rows.push_back(vec({row[0], row[1], row[2], row[3]}));
  n->params.emplace_back("", Param::makeList(std::move(rows)));
  return n;
}

NodePtr withChildren(NodePtr n, Evaluator& ev, const ast::ModuleInstantiation& inst,
                     const ContextPtr& ctx) {
  n->children = ev.instantiateChildren(inst, ctx);
  return n;
}

// ---- 3D primitives

NodePtr cube(Evaluator& ev, const ast::ModuleInstantiation& inst, const Arguments& args,
             const ContextPtr&) {
  Args a(ev, inst, args, {"size", "center"}, {});
  double s[3] = {1, 1, 1};
  if (const Value* v = a.get("size")) {
    double d0;
    if (!v->isUndef() && !v->getDouble(d0) && !allNumbers(*v, 3))
      ev.log().warning("Unable to convert cube(size=" + v->toEchoString() +
                           ", ...) parameter to a number or a vec3 of numbers",
                       inst.loc);
    double d;
    if (v->getDouble(d)) {
      s[0] = s[1] = s[2] = d;
    } else if (v->isVector() && v->vec().size() == 3) {
      // Read in order up to the first element that is no number: [2, undef, 3] is [2, 1, 1].
      for (size_t i = 0; i < 3 && v->vec()[i].getDouble(d); ++i) s[i] = d;
    }
  }
  auto n = node("cube");
  n->params.emplace_back("size", vec({s[0], s[1], s[2]}));
  n->params.emplace_back("center", Param::makeBool(a.flag("center")));
  return n;
}

NodePtr sphere(Evaluator& ev, const ast::ModuleInstantiation& inst, const Arguments& args,
               const ContextPtr&) {
  Args a(ev, inst, args, {"r"}, {"d"});
  double r = 1;
  if (a.has("d") && a.has("r"))
    ev.log().warning("Ignoring radius variable 'r' as diameter 'd' is defined too.", inst.loc);
  if (a.has("d"))
    r = a.number("d", 2) / 2;
  else
    r = a.number("r", 1);
  auto n = node("sphere");
  addFragments(ev, *n, &inst);
  n->params.emplace_back("r", Param::makeNumber(r));
  return n;
}

NodePtr cylinder(Evaluator& ev, const ast::ModuleInstantiation& inst, const Arguments& args,
                 const ContextPtr&) {
  Args a(ev, inst, args, {"h", "r1", "r2", "center"}, {"r", "d", "d1", "d2"});
  if ((a.has("r") && (a.has("r1") || a.has("r2"))) || (a.has("d") && (a.has("d1") || a.has("d2"))))
    ev.log().warning("Cylinder parameters ambiguous", inst.loc);
  if (a.has("d") && a.has("r"))
    ev.log().warning("Ignoring radius variable 'r' as diameter 'd' is defined too.", inst.loc);
  double h = a.number("h", 1);
  double r = a.has("d") ? a.number("d", 2) / 2 : a.number("r", 1);
  double r1 = a.has("d1") ? a.number("d1", 2) / 2 : a.number("r1", r);
  double r2 = a.has("d2") ? a.number("d2", 2) / 2 : a.number("r2", r);
  auto n = node("cylinder");
  addFragments(ev, *n, &inst);
  n->params.emplace_back("h", Param::makeNumber(h));
  n->params.emplace_back("r1", Param::makeNumber(r1));
  n->params.emplace_back("r2", Param::makeNumber(r2));
  n->params.emplace_back("center", Param::makeBool(a.flag("center")));
  return n;
}

NodePtr polyhedron(Evaluator& ev, const ast::ModuleInstantiation& inst, const Arguments& args,
                   const ContextPtr&) {
  Args a(ev, inst, args, {"points", "faces", "convexity"}, {"triangles"});
  auto n = node("polyhedron");
  const Value* pts = a.get("points");
  const Value* faces = a.get("faces");
  if (!faces && a.has("triangles")) {
    ev.log().message(Severity::Deprecated,
                     "polyhedron(triangles=[]) will be removed in future releases. Use "
                     "polyhedron(faces=[]) instead.");
    faces = a.get("triangles");
  }
  n->params.emplace_back("points", pts ? toParam(*pts) : Param());
  n->params.emplace_back("faces", faces ? toParam(*faces) : Param());
  n->params.emplace_back("convexity", Param::makeNumber(wholeConvexity(a.get("convexity"), 1)));
  return n;
}

// ---- 2D primitives

NodePtr square(Evaluator& ev, const ast::ModuleInstantiation& inst, const Arguments& args,
               const ContextPtr&) {
  Args a(ev, inst, args, {"size", "center"}, {});
  double s[2] = {1, 1};
  if (const Value* v = a.get("size")) {
    double d0;
    if (!v->isUndef() && !v->getDouble(d0) && !allNumbers(*v, 2))
      ev.log().warning("Unable to convert square(size=" + v->toEchoString() +
                           ", ...) parameter to a number or a vec2 of numbers",
                       inst.loc);
    double d;
    if (v->getDouble(d))
      s[0] = s[1] = d;
    else if (allNumbers(*v, 2))
      numbers(*v, 2, s);
  }
  auto n = node("square");
  n->params.emplace_back("size", vec({s[0], s[1]}));
  n->params.emplace_back("center", Param::makeBool(a.flag("center")));
  return n;
}

NodePtr circle(Evaluator& ev, const ast::ModuleInstantiation& inst, const Arguments& args,
               const ContextPtr&) {
  Args a(ev, inst, args, {"r"}, {"d"});
  if (a.has("d") && a.has("r"))
    ev.log().warning("Ignoring radius variable 'r' as diameter 'd' is defined too.", inst.loc);
  double r = a.has("d") ? a.number("d", 2) / 2 : a.number("r", 1);
  auto n = node("circle");
  addFragments(ev, *n, &inst);
  n->params.emplace_back("r", Param::makeNumber(r));
  return n;
}

NodePtr polygon(Evaluator& ev, const ast::ModuleInstantiation& inst, const Arguments& args,
                const ContextPtr&) {
  Args a(ev, inst, args, {"points", "paths", "convexity"}, {});
  auto n = node("polygon");
  const Value* pts = a.get("points");
  const Value* paths = a.get("paths");
  n->params.emplace_back("points", pts ? toParam(*pts) : Param());
  n->params.emplace_back("paths", paths ? toParam(*paths) : Param());
  n->params.emplace_back("convexity", Param::makeNumber(wholeConvexity(a.get("convexity"), 1)));
  return n;
}

// A script name as openscad prints it after harfbuzz read it as an ISO 15924 tag: the first
// four bytes, the first upper-cased and the rest lower-cased ("latin" -> "Lati", "ARAB" ->
// "Arab"), when that looks like a tag; otherwise (too short, not letters, the unknown script
// "Zzzz") the name as given.
std::string scriptTag(const std::string& s) {
  if (s.empty()) return s;
  std::string tag = s.substr(0, 4);
  while (tag.size() < 4) tag += ' ';
  tag[0] = char(static_cast<unsigned char>(tag[0]) & 0xDF);
  for (int i = 1; i < 4; ++i) tag[i] = char(static_cast<unsigned char>(tag[i]) | 0x20);
  auto byte = [&](int i) { return static_cast<unsigned char>(tag[i]); };
  bool looksLikeTag = (byte(0) & 0xE0) == 0x40 && (byte(1) & 0xE0) == 0x60 &&
                      (byte(2) & 0xE0) == 0x60 && (byte(3) & 0xE0) == 0x60;
  return looksLikeTag && tag != "Zzzz" ? tag : s;
}

// The script text() detects in its string: the one script all its letters share, "" when there
// is none (only digits, spaces, punctuation) or more than one. A table of the common scripts'
// blocks; code points outside it count as common.
std::string detectScript(const std::string& s) {
  struct Block {
    unsigned first, last;
    const char* tag;
  };
  static const Block blocks[] = {
      {0x41, 0x5A, "Latn"},       {0x61, 0x7A, "Latn"},     {0xAA, 0xAA, "Latn"},
      {0xBA, 0xBA, "Latn"},       {0xC0, 0xD6, "Latn"},     {0xD8, 0xF6, "Latn"},
      {0xF8, 0x2AF, "Latn"},      {0x1D00, 0x1D25, "Latn"}, {0x1E00, 0x1EFF, "Latn"},
      {0x2C60, 0x2C7F, "Latn"},   {0xA722, 0xA7FF, "Latn"}, {0xFB00, 0xFB06, "Latn"},
      {0xFF21, 0xFF3A, "Latn"},   {0xFF41, 0xFF5A, "Latn"}, {0x370, 0x373, "Grek"},
      {0x375, 0x377, "Grek"},     {0x37A, 0x37D, "Grek"},   {0x37F, 0x37F, "Grek"},
      {0x384, 0x384, "Grek"},     {0x386, 0x386, "Grek"},   {0x388, 0x3E1, "Grek"},
      {0x3F0, 0x3FF, "Grek"},     {0x1F00, 0x1FFE, "Grek"}, {0x400, 0x484, "Cyrl"},
      {0x487, 0x52F, "Cyrl"},     {0x2DE0, 0x2DFF, "Cyrl"}, {0xA640, 0xA69F, "Cyrl"},
      {0x531, 0x58A, "Armn"},     {0x58D, 0x58F, "Armn"},   {0x591, 0x5F4, "Hebr"},
      {0xFB1D, 0xFB4F, "Hebr"},   {0x600, 0x604, "Arab"},   {0x606, 0x60B, "Arab"},
      {0x60D, 0x61A, "Arab"},     {0x61C, 0x61E, "Arab"},   {0x620, 0x63F, "Arab"},
      {0x641, 0x64A, "Arab"},     {0x656, 0x66F, "Arab"},   {0x671, 0x6DC, "Arab"},
      {0x6DE, 0x6FF, "Arab"},     {0x750, 0x77F, "Arab"},   {0x8A0, 0x8FF, "Arab"},
      {0xFB50, 0xFDFF, "Arab"},   {0xFE70, 0xFEFC, "Arab"}, {0x900, 0x950, "Deva"},
      {0x953, 0x963, "Deva"},     {0x966, 0x97F, "Deva"},   {0xE01, 0xE3A, "Thai"},
      {0xE40, 0xE5B, "Thai"},     {0x10A0, 0x10FF, "Geor"}, {0x1100, 0x11FF, "Hang"},
      {0x3131, 0x318E, "Hang"},   {0xAC00, 0xD7A3, "Hang"}, {0x3041, 0x3096, "Hira"},
      {0x309D, 0x309F, "Hira"},   {0x30A1, 0x30FA, "Kana"}, {0x30FD, 0x30FF, "Kana"},
      {0x3400, 0x4DBF, "Hani"},   {0x4E00, 0x9FFF, "Hani"}, {0xF900, 0xFAFF, "Hani"},
      {0x20000, 0x2FA1F, "Hani"},
  };
  std::string found;
  for (size_t i = 0; i < s.size();) {
    unsigned char c = static_cast<unsigned char>(s[i]);
    int len = c < 0x80 ? 1 : c < 0xE0 ? 2 : c < 0xF0 ? 3 : 4;
    unsigned cp = len == 1 ? c : len == 2 ? c & 0x1F : len == 3 ? c & 0x0F : c & 0x07;
    for (int k = 1; k < len && i + k < s.size(); ++k)
      cp = (cp << 6) | (static_cast<unsigned char>(s[i + k]) & 0x3F);
    i += size_t(len);
    for (const Block& b : blocks)
      if (cp >= b.first && cp <= b.last) {
        if (found.empty())
          found = b.tag;
        else if (found != b.tag)
          return "";
        break;
      }
  }
  return found;
}

// The scripts harfbuzz writes right to left (the direction text() takes from a given script).
bool rightToLeftScript(const std::string& tag) {
  static const char* const rtl[] = {"Arab", "Hebr", "Syrc", "Thaa", "Cprt", "Khar", "Phnx", "Nkoo",
                                    "Lydi", "Avst", "Armi", "Phli", "Prti", "Sarb", "Orkh", "Samr",
                                    "Mand", "Mend", "Nbat", "Narb", "Palm", "Phlp", "Hatr", "Hung",
                                    "Adlm", "Rohg", "Sogo", "Sogd", "Elym", "Chrs", "Yezi", "Ougr"};
  for (const char* r : rtl)
    if (tag == r) return true;
  return false;
}

NodePtr text(Evaluator& ev, const ast::ModuleInstantiation& inst, const Arguments& args,
             const ContextPtr&) {
  Args a(ev, inst, args, {"text", "size", "font"},
         {"halign", "valign", "spacing", "direction", "language", "script"});
  auto given = [&](const char* k) {
    const Value* v = a.get(k);
    return v && v->isString();
  };
  auto str = [&](const char* k, const char* dflt) {
    return Param::makeString(given(k) ? a.get(k)->str() : std::string(dflt));
  };
  // A given script name (see scriptTag), else the script of the text's letters.
  std::string script = given("script") ? scriptTag(a.get("script")->str()) : "";
  if (script.empty() && given("text")) script = detectScript(a.get("text")->str());
  auto n = node("text");
  n->params.emplace_back("text", str("text", ""));
  n->params.emplace_back("size", Param::makeNumber(a.number("size", 10)));
  n->params.emplace_back("spacing", Param::makeNumber(a.number("spacing", 1)));
  n->params.emplace_back("font", str("font", ""));
  n->params.emplace_back("direction",
                         given("direction")
                             ? str("direction", "ltr")
                             : Param::makeString(rightToLeftScript(script) ? "rtl" : "ltr"));
  n->params.emplace_back("language", str("language", "en"));
  // openscad prints the script only when it has one.
  if (!script.empty()) n->params.emplace_back("script", Param::makeString(script));
  n->params.emplace_back("halign", str("halign", "left"));
  n->params.emplace_back("valign", str("valign", "baseline"));
  addFragments(ev, *n);
  return n;
}

NodePtr importFile(Evaluator& ev, const Arguments& args, const char* deprecatedName,
                   const ast::ModuleInstantiation& inst) {
  if (deprecatedName)
    ev.log().message(Severity::Deprecated,
                     "The " + std::string(deprecatedName) +
                         "() module will be removed in future releases. Use import() instead.",
                     &inst.loc);
  Args a(ev, inst, args, {"file", "layer", "convexity", "origin", "scale"},
         {"width", "height", "filename", "center", "dpi"});
  const Value* fv = a.get("file");
  if (const Value* old = a.get("filename")) {
    // The old name: DEPRECATED once per run, used when file is not given.
    if (ev.log().firstTime("import filename"))
      ev.log().message(Severity::Deprecated, "filename= is deprecated. Please use file=");
    if (!fv) fv = old;
  }
  std::string file = fileArgument(ev, inst.loc, fv);
  const Value* layer = a.get("layer");
  auto n = node("import");
  n->params.emplace_back("file", Param::makeString(file));
  n->params.emplace_back("layer",
                         Param::makeString(layer && layer->isString() ? layer->str() : ""));
  double o[2] = {0, 0};
  if (const Value* v = a.get("origin")) numbers(*v, 2, o);
  n->params.emplace_back("origin", vec({o[0], o[1]}));
  n->params.emplace_back("scale", Param::makeNumber(a.number("scale", 1)));
  n->params.emplace_back("convexity", Param::makeNumber(wholeConvexity(a.get("convexity"), 1)));
  addFragments(ev, *n);
  n->params.emplace_back("timestamp", Param::makeNumber(fileTimestamp(ev, inst.loc, file)));
  return n;
}

NodePtr import(Evaluator& ev, const ast::ModuleInstantiation& inst, const Arguments& args,
               const ContextPtr&) {
  return importFile(ev, args, nullptr, inst);
}
NodePtr importStl(Evaluator& ev, const ast::ModuleInstantiation& inst, const Arguments& args,
                  const ContextPtr&) {
  return importFile(ev, args, "import_stl", inst);
}
NodePtr importOff(Evaluator& ev, const ast::ModuleInstantiation& inst, const Arguments& args,
                  const ContextPtr&) {
  return importFile(ev, args, "import_off", inst);
}
NodePtr importDxf(Evaluator& ev, const ast::ModuleInstantiation& inst, const Arguments& args,
                  const ContextPtr&) {
  return importFile(ev, args, "import_dxf", inst);
}

NodePtr surface(Evaluator& ev, const ast::ModuleInstantiation& inst, const Arguments& args,
                const ContextPtr&) {
  Args a(ev, inst, args, {"file", "center", "convexity"}, {"invert"});
  std::string file = fileArgument(ev, inst.loc, a.get("file"));
  auto n = node("surface");
  n->params.emplace_back("file", Param::makeString(file));
  n->params.emplace_back("center", Param::makeBool(a.flag("center")));
  n->params.emplace_back("invert", Param::makeBool(a.flag("invert")));
  n->params.emplace_back("timestamp", Param::makeNumber(fileTimestamp(ev, inst.loc, file)));
  return n;
}

// ---- transforms

NodePtr translate(Evaluator& ev, const ast::ModuleInstantiation& inst, const Arguments& args,
                  const ContextPtr& ctx) {
  Args a(ev, inst, args, {"v"}, {});
  Matrix m = identity();
  // Only a vec2 or vec3 of numbers moves; anything else warns and leaves the identity.
  const Value* x = a.get("v");
  if (x && (allNumbers(*x, 3) || allNumbers(*x, 2))) {
    for (size_t i = 0; i < x->vec().size(); ++i) x->vec()[i].getDouble(m[i][3]);
  } else if (!isPair(x)) {
    ev.log().warning("Unable to convert translate(" + (x ? x->toEchoString() : "undef") +
                         ") parameter to a vec3 or vec2 of numbers",
                     inst.loc);
  }
  return withChildren(matrixNode(m), ev, inst, ctx);
}

Matrix rotationX(double a) {
  Matrix m = identity();
  double c = cos_degrees(a), s = sin_degrees(a);
  m[1][1] = c, m[1][2] = -s, m[2][1] = s, m[2][2] = c;
  return m;
}
Matrix rotationY(double a) {
  Matrix m = identity();
  double c = cos_degrees(a), s = sin_degrees(a);
  m[0][0] = c, m[0][2] = s, m[2][0] = -s, m[2][2] = c;
  return m;
}
Matrix rotationZ(double a) {
  Matrix m = identity();
  double c = cos_degrees(a), s = sin_degrees(a);
  m[0][0] = c, m[0][1] = -s, m[1][0] = s, m[1][1] = c;
  return m;
}

NodePtr rotate(Evaluator& ev, const ast::ModuleInstantiation& inst, const Arguments& args,
               const ContextPtr& ctx) {
  Args a(ev, inst, args, {"a", "v"}, {});
  Matrix m = identity();
  const Value* av = a.get("a");
  if (av && av->isVector() && a.has("v"))
    ev.log().warning("When parameter a is supplied as vector, v is ignored rotate(a=" +
                         av->toEchoString() + ", v=" + a.get("v")->toEchoString() + ")",
                     inst.loc);
  if (av && av->isVector()) {
    const ValueList& xs = av->vec();
    bool ok = xs.size() <= 3;
    {
      // openscad reads up to three angles from the last to the first; an element that is not
      // a number takes the value read just before it (the next element's, 0 for the last).
      double r[3] = {0, 0, 0}, last = 0;
      for (size_t k = std::min<size_t>(xs.size(), 3); k-- > 0;) {
        double d;
        if (xs[k].getDouble(d))
          last = d;
        else
          ok = false;
        r[k] = last;
      }
      m = multiply(rotationZ(r[2]), multiply(rotationY(r[1]), rotationX(r[0])));
    }
    if (!ok)
      ev.log().warning("Problem converting rotate(a=" + av->toEchoString() + ") parameter",
                       inst.loc);
  } else {
    double angle = 0;
    if (!av || !av->getDouble(angle))
      ev.log().warning(
          "Problem converting rotate(a=" + (av ? av->toEchoString() : "undef") + ") parameter",
          inst.loc);
    double axis[3] = {0, 0, 1};
    const Value* vv = a.get("v");
    if (vv && (allNumbers(*vv, 3) || allNumbers(*vv, 2))) {
      axis[2] = 0;
      for (size_t i = 0; i < vv->vec().size(); ++i) vv->vec()[i].getDouble(axis[i]);
      double len = std::sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]);
      // A zero axis is no rotation at all.
      if (!(len > 0)) return withChildren(matrixNode(m), ev, inst, ctx);
      for (double& x : axis) x /= len;
    } else if (vv && !vv->isUndef()) {
      ev.log().warning("Problem converting rotate(..., v=" + vv->toEchoString() + ") parameter",
                       inst.loc);
    }
    double c = cos_degrees(angle), s = sin_degrees(angle), t = 1 - c;
    double x = axis[0], y = axis[1], z = axis[2];
    m[0][0] = t * x * x + c, m[0][1] = t * x * y - s * z, m[0][2] = t * x * z + s * y;
    m[1][0] = t * x * y + s * z, m[1][1] = t * y * y + c, m[1][2] = t * y * z - s * x;
    m[2][0] = t * x * z - s * y, m[2][1] = t * y * z + s * x, m[2][2] = t * z * z + c;
  }
  return withChildren(matrixNode(m), ev, inst, ctx);
}

NodePtr scale(Evaluator& ev, const ast::ModuleInstantiation& inst, const Arguments& args,
              const ContextPtr& ctx) {
  Args a(ev, inst, args, {"v"}, {});
  double s[3] = {1, 1, 1};
  const Value* v = a.get("v");
  double d;
  if (v && v->getDouble(d)) {
    s[0] = s[1] = s[2] = d;
  } else if (v && (allNumbers(*v, 3) || allNumbers(*v, 2))) {
    for (size_t i = 0; i < v->vec().size(); ++i) v->vec()[i].getDouble(s[i]);
  } else if (!isPair(v)) {
    ev.log().warning("Unable to convert scale(" + (v ? v->toEchoString() : "undef") +
                         ") parameter to a number, a vec3 or vec2 of numbers or a number",
                     inst.loc);
  }
  Matrix m = identity();
  for (int i = 0; i < 3; ++i) m[i][i] = s[i];
  return withChildren(matrixNode(m), ev, inst, ctx);
}

NodePtr mirror(Evaluator& ev, const ast::ModuleInstantiation& inst, const Arguments& args,
               const ContextPtr& ctx) {
  Args a(ev, inst, args, {"v"}, {});
  // Without a usable vector openscad mirrors in x.
  double v[3] = {1, 0, 0};
  const Value* mv = a.get("v");
  if (mv && (allNumbers(*mv, 3) || allNumbers(*mv, 2))) {
    v[0] = 0;
    for (size_t i = 0; i < mv->vec().size(); ++i) mv->vec()[i].getDouble(v[i]);
  } else if (!isPair(mv)) {
    ev.log().warning("Unable to convert mirror(" + (mv ? mv->toEchoString() : "undef") +
                         ") parameter to a vec3 or vec2 of numbers",
                     inst.loc);
  }
  Matrix m = identity();
  double len2 = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
  // I - 2 v v^T / |v|^2, without a square root: mirror([1, 1, 0]) has exact zeros. Only the
  // zero vector is no mirror (a tiny one whose square underflows gives nan, as openscad).
  if (v[0] != 0 || v[1] != 0 || v[2] != 0)
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) m[i][j] = (i == j ? 1.0 : 0.0) - 2 * v[i] * v[j] / len2;
  return withChildren(matrixNode(m), ev, inst, ctx);
}

NodePtr multmatrix(Evaluator& ev, const ast::ModuleInstantiation& inst, const Arguments& args,
                   const ContextPtr& ctx) {
  Args a(ev, inst, args, {"m"}, {});
  Matrix m = identity();
  // Up to 4 rows of up to 4 numbers each fill the identity's top left; anything else (a fifth
  // row or column, a non-number) leaves the identity. The result is divided by its bottom
  // right element, as a projective matrix.
  if (const Value* v = a.get("m"); v && v->isVector() && v->vec().size() <= 4) {
    Matrix r = identity();
    bool ok = true;
    for (size_t i = 0; ok && i < v->vec().size(); ++i) {
      const Value& row = v->vec()[i];
      ok = row.isVector() && row.vec().size() <= 4;
      for (size_t j = 0; ok && j < row.vec().size(); ++j) ok = row.vec()[j].getDouble(r[i][j]);
    }
    if (ok) {
      double w = r[3][3];
      if (w != 1)
        for (auto& row : r)
          for (double& x : row) x /= w;
      m = r;
    }
  }
  return withChildren(matrixNode(m), ev, inst, ctx);
}

NodePtr resize(Evaluator& ev, const ast::ModuleInstantiation& inst, const Arguments& args,
               const ContextPtr& ctx) {
  Args a(ev, inst, args, {"newsize", "auto", "convexity"}, {});
  // newsize is read only from a vector (an element that is no number counts 0), auto from a
  // bool or a vector of bools.
  double s[3] = {0, 0, 0};
  if (const Value* v = a.get("newsize"); v && v->isVector())
    for (size_t i = 0; i < 3 && i < v->vec().size(); ++i) v->vec()[i].getDouble(s[i]);
  double au[3] = {0, 0, 0};
  if (const Value* v = a.get("auto")) {
    if (v->isBool())
      au[0] = au[1] = au[2] = v->toBool();
    else if (v->isVector())
      for (size_t i = 0; i < 3 && i < v->vec().size(); ++i) au[i] = v->vec()[i].toBool();
  }
  auto n = node("resize");
  n->params.emplace_back("newsize", vec({s[0], s[1], s[2]}));
  n->params.emplace_back("auto", vec({au[0], au[1], au[2]}));
  n->params.emplace_back("convexity", Param::makeNumber(a.number("convexity", 0)));
  return withChildren(n, ev, inst, ctx);
}

NodePtr color(Evaluator& ev, const ast::ModuleInstantiation& inst, const Arguments& args,
              const ContextPtr& ctx);

NodePtr offset(Evaluator& ev, const ast::ModuleInstantiation& inst, const Arguments& args,
               const ContextPtr& ctx) {
  Args a(ev, inst, args, {"r"}, {"delta", "chamfer"});
  auto n = node("offset");
  // A numeric r wins, then a numeric delta; otherwise r = 1.
  double r, delta;
  const Value* rv = a.get("r");
  const Value* dv = a.get("delta");
  if (rv && rv->getDouble(r)) {
    n->params.emplace_back("r", Param::makeNumber(r));
  } else if (dv && dv->getDouble(delta)) {
    n->params.emplace_back("delta", Param::makeNumber(delta));
    n->params.emplace_back("chamfer", Param::makeBool(a.flag("chamfer")));
  } else {
    n->params.emplace_back("r", Param::makeNumber(1));
  }
  addFragments(ev, *n);
  return withChildren(n, ev, inst, ctx);
}

template <const char* Name>
NodePtr plain(Evaluator& ev, const ast::ModuleInstantiation& inst, const Arguments&,
              const ContextPtr& ctx) {
  return withChildren(node(Name), ev, inst, ctx);
}

// Like plain, with openscad's argument check (hull warns about arguments, union does not).
template <const char* Name>
NodePtr checked(Evaluator& ev, const ast::ModuleInstantiation& inst, const Arguments& args,
                const ContextPtr& ctx) {
  Args a(ev, inst, args, {}, {});
  return withChildren(node(Name), ev, inst, ctx);
}

template <const char* Name, int DefaultConvexity>
NodePtr withConvexity(Evaluator& ev, const ast::ModuleInstantiation& inst, const Arguments& args,
                      const ContextPtr& ctx) {
  Args a(ev, inst, args, {"convexity"}, {});
  auto n = node(Name);
  n->params.emplace_back("convexity", Param::makeNumber(a.number("convexity", DefaultConvexity)));
  return withChildren(n, ev, inst, ctx);
}

constexpr char kUnion[] = "union";
constexpr char kDifference[] = "difference";
constexpr char kIntersection[] = "intersection";
constexpr char kHull[] = "hull";
constexpr char kGroup[] = "group";
constexpr char kMinkowski[] = "minkowski";
constexpr char kRender[] = "render";

// The parameters of an extrusion's file form: file, layer, origin, (rotate_extrude: scale,)
// timestamp.
void addFileParams(Evaluator& ev, const ast::ModuleInstantiation& inst, const Args& a,
                   const std::string& file, bool withScale, Node& n) {
  const Value* layer = a.get("layer");
  n.params.emplace_back("file", Param::makeString(file));
  n.params.emplace_back("layer", Param::makeString(layer && layer->isString() ? layer->str() : ""));
  double o[2] = {0, 0};
  if (const Value* v = a.get("origin")) numbers(*v, 2, o);
  n.params.emplace_back("origin", vec({o[0], o[1]}));
  if (withScale) n.params.emplace_back("scale", Param::makeNumber(a.number("scale", 1)));
  n.params.emplace_back("timestamp", Param::makeNumber(fileTimestamp(ev, inst.loc, file)));
}

NodePtr linearExtrude(Evaluator& ev, const ast::ModuleInstantiation& inst, const Arguments& args,
                      const ContextPtr& ctx) {
  Args a(ev, inst, args,
         {"file", "layer", "height", "origin", "scale", "center", "twist", "slices"},
         {"convexity"});
  auto n = node("linear_extrude");
  // The deprecated file form: a non-empty file name; the children are ignored.
  const Value* fv = a.get("file");
  bool fromFile = fv && fv->isString() && !fv->str().empty();
  std::string file = fromFile ? fileArgument(ev, inst.loc, fv) : "";
  if (fromFile) {
    deprecateFileReading(ev, "linear_extrude");
    addFileParams(ev, inst, a, file, false, *n);
  }
  // height: the named (or third positional) one, else a first positional number, else 100;
  // never below 0.
  double height = 100;
  if (const Value* h = a.get("height"); !(h && h->getDouble(height))) {
    height = 100;
    if (!args.empty() && args[0].name.empty()) args[0].value.getDouble(height);
  }
  n->params.emplace_back("height", Param::makeNumber(std::max(height, 0.0)));
  n->params.emplace_back("center", Param::makeBool(a.flag("center")));
  n->params.emplace_back("convexity", Param::makeNumber(wholeConvexity(a.get("convexity"), 1)));
  double twist = 0;
  if (const Value* t = a.get("twist")) t->getDouble(twist);
  if (twist != 0) n->params.emplace_back("twist", Param::makeNumber(twist));
  // slices print (as a whole number, instead of the fragment variables) when at least 1.
  double slices = 0;
  if (const Value* sv = a.get("slices")) sv->getDouble(slices);
  bool haveSlices = slices >= 1 && slices <= 2147483647.0;
  if (haveSlices) n->params.emplace_back("slices", Param::makeNumber(std::trunc(slices)));
  // scale: a number or a vec2 of numbers, each at least 0.
  double s[2] = {1, 1};
  if (const Value* v = a.get("scale")) {
    double d;
    if (v->getDouble(d))
      s[0] = s[1] = d;
    else if (allNumbers(*v, 2))
      numbers(*v, 2, s);
  }
  n->params.emplace_back("scale", vec({std::max(s[0], 0.0), std::max(s[1], 0.0)}));
  if (!haveSlices) addFragments(ev, *n);
  if (fromFile) return n;
  return withChildren(n, ev, inst, ctx);
}

NodePtr rotateExtrude(Evaluator& ev, const ast::ModuleInstantiation& inst, const Arguments& args,
                      const ContextPtr& ctx) {
  Args a(ev, inst, args, {"file", "layer", "origin", "scale"}, {"angle", "convexity"});
  auto n = node("rotate_extrude");
  // The deprecated file form: any file value that prints non-empty; the children are ignored.
  std::string file = fileArgument(ev, inst.loc, a.get("file"));
  bool fromFile = !file.empty();
  if (fromFile) {
    deprecateFileReading(ev, "rotate_extrude");
    addFileParams(ev, inst, a, file, true, *n);
  }
  // angle: a number in (-360, 360]; anything else is a full turn.
  double angle = a.number("angle", 360);
  if (!(angle > -360 && angle <= 360)) angle = 360;
  n->params.emplace_back("angle", Param::makeNumber(angle));
  n->params.emplace_back("convexity", Param::makeNumber(wholeConvexity(a.get("convexity"), 2)));
  addFragments(ev, *n);
  if (fromFile) return n;
  return withChildren(n, ev, inst, ctx);
}

NodePtr dxfLinearExtrude(Evaluator& ev, const ast::ModuleInstantiation& inst, const Arguments& args,
                         const ContextPtr& ctx) {
  ev.log().message(Severity::Deprecated,
                   "The dxf_linear_extrude() module will be removed in future releases. Use "
                   "linear_extrude() instead.",
                   &inst.loc);
  return linearExtrude(ev, inst, args, ctx);
}

NodePtr dxfRotateExtrude(Evaluator& ev, const ast::ModuleInstantiation& inst, const Arguments& args,
                         const ContextPtr& ctx) {
  ev.log().message(Severity::Deprecated,
                   "The dxf_rotate_extrude() module will be removed in future releases. Use "
                   "rotate_extrude() instead.",
                   &inst.loc);
  return rotateExtrude(ev, inst, args, ctx);
}

NodePtr projection(Evaluator& ev, const ast::ModuleInstantiation& inst, const Arguments& args,
                   const ContextPtr& ctx) {
  Args a(ev, inst, args, {"cut"}, {"convexity"});
  auto n = node("projection");
  n->params.emplace_back("cut", Param::makeBool(a.flag("cut")));
  n->params.emplace_back("convexity", Param::makeNumber(a.number("convexity", 0)));
  return withChildren(n, ev, inst, ctx);
}

// SVG/CSS colour keywords (the table openscad's color() accepts), as 0xRRGGBB.
const std::map<std::string, unsigned>& colorTable() {
  static const std::map<std::string, unsigned> table = {
      {"aliceblue", 0xF0F8FF},
      {"antiquewhite", 0xFAEBD7},
      {"aqua", 0x00FFFF},
      {"aquamarine", 0x7FFFD4},
      {"azure", 0xF0FFFF},
      {"beige", 0xF5F5DC},
      {"bisque", 0xFFE4C4},
      {"black", 0x000000},
      {"blanchedalmond", 0xFFEBCD},
      {"blue", 0x0000FF},
      {"blueviolet", 0x8A2BE2},
      {"brown", 0xA52A2A},
      {"burlywood", 0xDEB887},
      {"cadetblue", 0x5F9EA0},
      {"chartreuse", 0x7FFF00},
      {"chocolate", 0xD2691E},
      {"coral", 0xFF7F50},
      {"cornflowerblue", 0x6495ED},
      {"cornsilk", 0xFFF8DC},
      {"crimson", 0xDC143C},
      {"cyan", 0x00FFFF},
      {"darkblue", 0x00008B},
      {"darkcyan", 0x008B8B},
      {"darkgoldenrod", 0xB8860B},
      {"darkgray", 0xA9A9A9},
      {"darkgreen", 0x006400},
      {"darkgrey", 0xA9A9A9},
      {"darkkhaki", 0xBDB76B},
      {"darkmagenta", 0x8B008B},
      {"darkolivegreen", 0x556B2F},
      {"darkorange", 0xFF8C00},
      {"darkorchid", 0x9932CC},
      {"darkred", 0x8B0000},
      {"darksalmon", 0xE9967A},
      {"darkseagreen", 0x8FBC8F},
      {"darkslateblue", 0x483D8B},
      {"darkslategray", 0x2F4F4F},
      {"darkslategrey", 0x2F4F4F},
      {"darkturquoise", 0x00CED1},
      {"darkviolet", 0x9400D3},
      {"deeppink", 0xFF1493},
      {"deepskyblue", 0x00BFFF},
      {"dimgray", 0x696969},
      {"dimgrey", 0x696969},
      {"dodgerblue", 0x1E90FF},
      {"firebrick", 0xB22222},
      {"floralwhite", 0xFFFAF0},
      {"forestgreen", 0x228B22},
      {"fuchsia", 0xFF00FF},
      {"gainsboro", 0xDCDCDC},
      {"ghostwhite", 0xF8F8FF},
      {"gold", 0xFFD700},
      {"goldenrod", 0xDAA520},
      {"gray", 0x808080},
      {"grey", 0x808080},
      {"green", 0x008000},
      {"greenyellow", 0xADFF2F},
      {"honeydew", 0xF0FFF0},
      {"hotpink", 0xFF69B4},
      {"indianred", 0xCD5C5C},
      {"indigo", 0x4B0082},
      {"ivory", 0xFFFFF0},
      {"khaki", 0xF0E68C},
      {"lavender", 0xE6E6FA},
      {"lavenderblush", 0xFFF0F5},
      {"lawngreen", 0x7CFC00},
      {"lemonchiffon", 0xFFFACD},
      {"lightblue", 0xADD8E6},
      {"lightcoral", 0xF08080},
      {"lightcyan", 0xE0FFFF},
      {"lightgoldenrodyellow", 0xFAFAD2},
      {"lightgray", 0xD3D3D3},
      {"lightgreen", 0x90EE90},
      {"lightgrey", 0xD3D3D3},
      {"lightpink", 0xFFB6C1},
      {"lightsalmon", 0xFFA07A},
      {"lightseagreen", 0x20B2AA},
      {"lightskyblue", 0x87CEFA},
      {"lightslategray", 0x778899},
      {"lightslategrey", 0x778899},
      {"lightsteelblue", 0xB0C4DE},
      {"lightyellow", 0xFFFFE0},
      {"lime", 0x00FF00},
      {"limegreen", 0x32CD32},
      {"linen", 0xFAF0E6},
      {"magenta", 0xFF00FF},
      {"maroon", 0x800000},
      {"mediumaquamarine", 0x66CDAA},
      {"mediumblue", 0x0000CD},
      {"mediumorchid", 0xBA55D3},
      {"mediumpurple", 0x9370DB},
      {"mediumseagreen", 0x3CB371},
      {"mediumslateblue", 0x7B68EE},
      {"mediumspringgreen", 0x00FA9A},
      {"mediumturquoise", 0x48D1CC},
      {"mediumvioletred", 0xC71585},
      {"midnightblue", 0x191970},
      {"mintcream", 0xF5FFFA},
      {"mistyrose", 0xFFE4E1},
      {"moccasin", 0xFFE4B5},
      {"navajowhite", 0xFFDEAD},
      {"navy", 0x000080},
      {"oldlace", 0xFDF5E6},
      {"olive", 0x808000},
      {"olivedrab", 0x6B8E23},
      {"orange", 0xFFA500},
      {"orangered", 0xFF4500},
      {"orchid", 0xDA70D6},
      {"palegoldenrod", 0xEEE8AA},
      {"palegreen", 0x98FB98},
      {"paleturquoise", 0xAFEEEE},
      {"palevioletred", 0xDB7093},
      {"papayawhip", 0xFFEFD5},
      {"peachpuff", 0xFFDAB9},
      {"peru", 0xCD853F},
      {"pink", 0xFFC0CB},
      {"plum", 0xDDA0DD},
      {"powderblue", 0xB0E0E6},
      {"purple", 0x800080},
      {"rebeccapurple", 0x663399},
      {"red", 0xFF0000},
      {"rosybrown", 0xBC8F8F},
      {"royalblue", 0x4169E1},
      {"saddlebrown", 0x8B4513},
      {"salmon", 0xFA8072},
      {"sandybrown", 0xF4A460},
      {"seagreen", 0x2E8B57},
      {"seashell", 0xFFF5EE},
      {"sienna", 0xA0522D},
      {"silver", 0xC0C0C0},
      {"skyblue", 0x87CEEB},
      {"slateblue", 0x6A5ACD},
      {"slategray", 0x708090},
      {"slategrey", 0x708090},
      {"snow", 0xFFFAFA},
      {"springgreen", 0x00FF7F},
      {"steelblue", 0x4682B4},
      {"tan", 0xD2B48C},
      {"teal", 0x008080},
      {"thistle", 0xD8BFD8},
      {"tomato", 0xFF6347},
      {"turquoise", 0x40E0D0},
      {"violet", 0xEE82EE},
      {"wheat", 0xF5DEB3},
      {"white", 0xFFFFFF},
      {"whitesmoke", 0xF5F5F5},
      {"yellow", 0xFFFF00},
      {"yellowgreen", 0x9ACD32},
  };
  return table;
}

bool parseHexColor(const std::string& s, double* rgba) {
  if (s.empty() || s[0] != '#') return false;
  std::string h = s.substr(1);
  for (char c : h)
    if (!std::isxdigit(static_cast<unsigned char>(c))) return false;
  auto hex = [](char c) {
    return std::isdigit(static_cast<unsigned char>(c)) ? c - '0' : (c | 32) - 'a' + 10;
  };
  if (h.size() == 3 || h.size() == 4) {
    for (size_t i = 0; i < h.size(); ++i) rgba[i] = hex(h[i]) * 17 / 255.0;
    return true;
  }
  if (h.size() == 6 || h.size() == 8) {
    for (size_t i = 0; i < h.size() / 2; ++i)
      rgba[i] = (hex(h[2 * i]) * 16 + hex(h[2 * i + 1])) / 255.0;
    return true;
  }
  return false;
}

NodePtr color(Evaluator& ev, const ast::ModuleInstantiation& inst, const Arguments& args,
              const ContextPtr& ctx) {
  Args a(ev, inst, args, {"c", "alpha"}, {});
  double rgba[4] = {-1, -1, -1, 1};
  if (const Value* c = a.get("c")) {
    if (c->isVector()) {
      // Up to four components over an opaque white; an element that is no number counts 0.
      for (double& x : rgba) x = 1;
      for (size_t i = 0; i < 4 && i < c->vec().size(); ++i) {
        double d = 0;
        if (!c->vec()[i].getDouble(d)) d = 0;
        rgba[i] = d;
        if (d < 0 || d > 1) {
          char buf[64];
          std::snprintf(buf, sizeof buf, "%.1f", d);
          ev.log().warning(std::string("color() expects numbers between 0.0 and 1.0. Value of ") +
                               buf + " is out of range",
                           inst.loc);
        }
      }
    } else if (c->isString()) {
      std::string name;
      for (char ch : c->str()) name += char(std::tolower(static_cast<unsigned char>(ch)));
      auto it = colorTable().find(name);
      if (parseHexColor(name, rgba)) {
        // "#rgb", "#rgba", "#rrggbb", "#rrggbbaa"
      } else if (name == "transparent") {
        rgba[0] = rgba[1] = rgba[2] = rgba[3] = 0;
      } else if (it != colorTable().end()) {
        rgba[0] = double((it->second >> 16) & 0xFF) / 255.0;
        rgba[1] = double((it->second >> 8) & 0xFF) / 255.0;
        rgba[2] = double(it->second & 0xFF) / 255.0;
      } else {
        ev.log().warning("Unable to parse color \"" + c->str() + "\"", inst.loc);
        ev.log().message(Severity::Plain, "Please see https://en.wikipedia.org/wiki/Web_colors");
      }
    }
  }
  if (const Value* al = a.get("alpha")) al->getDouble(rgba[3]);
  auto n = node("color");
  n->params.emplace_back("", vec({rgba[0], rgba[1], rgba[2], rgba[3]}));
  return withChildren(n, ev, inst, ctx);
}

}  // namespace

// openscad warns at every further `!` instantiation after the first one it met (the same
// instantiation again, in a loop, is not a further one).
void noteRootModifier(Evaluator& ev, const ast::ModuleInstantiation& inst) {
  if (!inst.isRoot) return;
  bool first = ev.log().firstTime("root modifier");
  bool again = !ev.log().firstTime("root modifier at " + std::to_string(uintptr_t(&inst)));
  if (!first && !again) ev.log().warning("More than one Root Modifier (!)", inst.loc);
}

BuiltinModule findBuiltinModule(const std::string& name) {
  static const std::map<std::string, BuiltinModule> modules = {
      {"cube", cube},
      {"sphere", sphere},
      {"cylinder", cylinder},
      {"polyhedron", polyhedron},
      {"square", square},
      {"circle", circle},
      {"polygon", polygon},
      {"text", text},
      {"import", import},
      {"import_stl", importStl},
      {"import_off", importOff},
      {"import_dxf", importDxf},
      {"surface", surface},
      {"translate", translate},
      {"rotate", rotate},
      {"scale", scale},
      {"mirror", mirror},
      {"multmatrix", multmatrix},
      {"resize", resize},
      {"color", color},
      {"offset", offset},
      {"union", plain<kUnion>},
      {"difference", plain<kDifference>},
      {"intersection", plain<kIntersection>},
      {"hull", checked<kHull>},
      {"group", plain<kGroup>},
      {"minkowski", withConvexity<kMinkowski, 0>},
      {"render", withConvexity<kRender, 1>},
      {"linear_extrude", linearExtrude},
      {"rotate_extrude", rotateExtrude},
      {"dxf_linear_extrude", dxfLinearExtrude},
      {"dxf_rotate_extrude", dxfRotateExtrude},
      {"projection", projection},
  };
  auto it = modules.find(name);
  return it == modules.end() ? nullptr : it->second;
}

}  // namespace scad
