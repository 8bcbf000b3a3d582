// Builtin functions with openscad 2021.01's argument rules and warning texts. Every rule
// here was checked against `openscad -o x.echo` on small inputs.
#include "builtin_functions.h"

#include <unistd.h>

#include <cfloat>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <unordered_map>

namespace scad {

namespace {

// --- argument helpers -------------------------------------------------------------------------

void warnCount(const char* name, Log& log, const ast::Location& loc) {
  log.warning(std::string(name) + "() number of parameters does not match", loc);
}

void warnConvert(const char* name, Log& log, const ast::Location& loc) {
  log.warning(std::string(name) + "() parameter could not be converted", loc);
}

bool oneNumber(const char* name, const Arguments& a, Log& log, const ast::Location& loc,
               double& x) {
  if (a.size() != 1) {
    warnCount(name, log, loc);
    return false;
  }
  if (!a[0].value.getDouble(x)) {
    warnConvert(name, log, loc);
    return false;
  }
  return true;
}

bool twoNumbers(const char* name, const Arguments& a, Log& log, const ast::Location& loc, double& x,
                double& y) {
  if (a.size() != 2) {
    warnCount(name, log, loc);
    return false;
  }
  if (!a[0].value.getDouble(x) || !a[1].value.getDouble(y)) {
    warnConvert(name, log, loc);
    return false;
  }
  return true;
}

// openscad's numeric view of a value where it does not check types: numbers as themselves,
// everything else (bool included) as 0.
double numberOrZero(const Value& v) { return v.isNumber() ? v.toDouble() : 0.0; }

// --- one- and two-number math -------------------------------------------------------------------

#define SCAD_MATH1(fname, expr)                                              \
  Value fn_##fname(const Arguments& a, Log& log, const ast::Location& loc) { \
    double x;                                                                \
    if (!oneNumber(#fname, a, log, loc, x)) return Value();                  \
    return Value(expr);                                                      \
  }

double signOf(double x) { return x < 0 ? -1.0 : (x > 0 ? 1.0 : 0.0); }

SCAD_MATH1(abs, std::fabs(x))
SCAD_MATH1(sign, signOf(x))
SCAD_MATH1(sin, sin_degrees(x))
SCAD_MATH1(cos, cos_degrees(x))
SCAD_MATH1(tan, tan_degrees(x))
SCAD_MATH1(asin, asin_degrees(x))
SCAD_MATH1(acos, acos_degrees(x))
SCAD_MATH1(atan, atan_degrees(x))
SCAD_MATH1(floor, std::floor(x))
SCAD_MATH1(ceil, std::ceil(x))
SCAD_MATH1(round, std::round(x))
SCAD_MATH1(sqrt, std::sqrt(x))
SCAD_MATH1(exp, std::exp(x))
SCAD_MATH1(ln, std::log(x))

#undef SCAD_MATH1

Value fn_atan2(const Arguments& a, Log& log, const ast::Location& loc) {
  double y, x;
  if (!twoNumbers("atan2", a, log, loc, y, x)) return Value();
  return Value(atan2_degrees(y, x));
}

Value fn_pow(const Arguments& a, Log& log, const ast::Location& loc) {
  double b, e;
  if (!twoNumbers("pow", a, log, loc, b, e)) return Value();
  return Value(std::pow(b, e));
}

// log(x) is ln(x) / ln(10) (not log10: log(1000) != 3 in openscad), log(b, x) is
// ln(x) / ln(b).
Value fn_log(const Arguments& a, Log& log, const ast::Location& loc) {
  if (a.size() == 1) {
    double x;
    if (!a[0].value.getDouble(x)) {
      warnConvert("log", log, loc);
      return Value();
    }
    return Value(std::log(x) / std::log(10.0));
  }
  if (a.size() == 2) {
    double b, x;
    if (!a[0].value.getDouble(b) || !a[1].value.getDouble(x)) {
      warnConvert("log", log, loc);
      return Value();
    }
    return Value(std::log(x) / std::log(b));
  }
  warnCount("log", log, loc);
  return Value();
}

// --- min / max
// -------------------------------------------------------------------------------------

// One vector: fold with a silent `<` (mismatched types compare false, so min(["a", 1]) is
// "a"). Several arguments: all must be numbers.
Value minMax(const char* name, bool isMax, const Arguments& a, Log& log, const ast::Location& loc) {
  if (a.empty()) {
    warnCount(name, log, loc);
    return Value();
  }
  if (a.size() == 1) {
    const Value& v = a[0].value;
    if (v.isNumber()) return v;
    if (!v.isVector() || v.vec().empty()) {
      warnConvert(name, log, loc);
      return Value();
    }
    const ValueList& list = v.vec();
    Value best = list[0];
    std::string ignored;
    for (size_t i = 1; i < list.size(); ++i) {
      Value r = isMax ? lessThan(best, list[i], ignored) : lessThan(list[i], best, ignored);
      if (r.isBool() && r.toBool()) best = list[i];
    }
    return best;
  }
  double best = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    double x;
    if (!a[i].value.getDouble(x)) {
      warnConvert(name, log, loc);
      return Value();
    }
    if (i == 0 || (isMax ? x > best : x < best)) best = x;
  }
  return Value(best);
}

Value fn_min(const Arguments& a, Log& log, const ast::Location& loc) {
  return minMax("min", false, a, log, loc);
}

Value fn_max(const Arguments& a, Log& log, const ast::Location& loc) {
  return minMax("max", true, a, log, loc);
}

// --- vectors -----------------------------------------------------------------------------------

Value fn_norm(const Arguments& a, Log& log, const ast::Location& loc) {
  if (a.size() != 1) {
    warnCount("norm", log, loc);
    return Value();
  }
  const Value& v = a[0].value;
  if (!v.isVector()) return Value();
  double sum = 0;
  for (const Value& e : v.vec()) {
    if (!e.isNumber()) {
      log.warning("Incorrect arguments to norm()", loc);
      return Value();
    }
    sum += e.toDouble() * e.toDouble();
  }
  return Value(std::sqrt(sum));
}

bool checkCrossVector(const ValueList& v, Log& log, const ast::Location& loc) {
  for (const Value& e : v) {
    if (!e.isNumber()) {
      log.warning("Invalid value in parameter vector for cross()", loc);
      return false;
    }
    double d = e.toDouble();
    if (std::isnan(d)) {
      log.warning("Invalid value (NaN) in parameter vector for cross()", loc);
      return false;
    }
    if (std::isinf(d)) {
      log.warning("Invalid value (INF) in parameter vector for cross()", loc);
      return false;
    }
  }
  return true;
}

Value fn_cross(const Arguments& a, Log& log, const ast::Location& loc) {
  if (a.size() != 2) {
    log.warning("Invalid number of parameters for cross()", loc);
    return Value();
  }
  if (!a[0].value.isVector() || !a[1].value.isVector()) {
    log.warning("Invalid type of parameters for cross()", loc);
    return Value();
  }
  const ValueList& u = a[0].value.vec();
  const ValueList& v = a[1].value.vec();
  if (u.size() == 2 && v.size() == 2) {
    // 2D: the z component, without type checks (non-numbers count as 0), as openscad.
    return Value(numberOrZero(u[0]) * numberOrZero(v[1]) - numberOrZero(u[1]) * numberOrZero(v[0]));
  }
  if (u.size() != 3 || v.size() != 3) {
    log.warning("Invalid vector size of parameter for cross()", loc);
    return Value();
  }
  if (!checkCrossVector(u, log, loc) || !checkCrossVector(v, log, loc)) return Value();
  double u0 = u[0].toDouble(), u1 = u[1].toDouble(), u2 = u[2].toDouble();
  double v0 = v[0].toDouble(), v1 = v[1].toDouble(), v2 = v[2].toDouble();
  return Value(
      ValueList{Value(u1 * v2 - u2 * v1), Value(u2 * v0 - u0 * v2), Value(u0 * v1 - u1 * v0)});
}

Value fn_len(const Arguments& a, Log& log, const ast::Location& loc) {
  if (a.size() != 1) {
    warnCount("len", log, loc);
    return Value();
  }
  const Value& v = a[0].value;
  if (v.isVector() || v.isString()) return Value(static_cast<double>(v.length()));
  warnConvert("len", log, loc);
  return Value();
}

Value fn_concat(const Arguments& a, Log&, const ast::Location&) {
  size_t n = 0;
  for (const CallArgument& arg : a) n += arg.value.isVector() ? arg.value.vec().size() : 1;
  ValueList out;
  out.reserve(n);
  for (const CallArgument& arg : a) {
    if (arg.value.isVector()) {
      const ValueList& v = arg.value.vec();
      out.insert(out.end(), v.begin(), v.end());
    } else {
      out.push_back(arg.value);
    }
  }
  return Value(std::move(out));
}

bool lookupEntry(const Value& entry, double& key, double& value) {
  if (!entry.isVector()) return false;
  const ValueList& e = entry.vec();
  if (e.size() != 2 || !e[0].isNumber() || !e[1].isNumber()) return false;
  key = e[0].toDouble();
  value = e[1].toDouble();
  return true;
}

// Linear interpolation in an unsorted [key, value] table; outside the keys, the value of the
// nearest key. Invalid entries are skipped, except that an invalid first entry gives undef.
Value fn_lookup(const Arguments& a, Log& log, const ast::Location& loc) {
  if (a.size() != 2) {
    warnCount("lookup", log, loc);
    return Value();
  }
  double p;
  if (!a[0].value.getDouble(p) || !std::isfinite(p)) {
    log.warning("lookup(" + a[0].value.toEchoString() + ", ...) first argument is not a number",
                loc);
    return Value();
  }
  if (!a[1].value.isVector()) return Value();
  const ValueList& table = a[1].value.vec();
  double lowKey, lowValue;
  if (table.empty() || !lookupEntry(table[0], lowKey, lowValue)) return Value();
  double highKey = lowKey, highValue = lowValue;
  for (size_t i = 1; i < table.size(); ++i) {
    double k, v;
    if (!lookupEntry(table[i], k, v)) continue;
    if (k <= p && (k > lowKey || lowKey > p)) {
      lowKey = k;
      lowValue = v;
    }
    if (k >= p && (k < highKey || highKey < p)) {
      highKey = k;
      highValue = v;
    }
  }
  if (lowKey > p) return Value(highValue);
  if (highKey < p) return Value(lowValue);
  if (lowKey == highKey) return Value(lowValue);
  double f = (p - lowKey) / (highKey - lowKey);
  return Value(highValue * f + lowValue * (1 - f));
}

// --- strings -------------------------------------------------------------------------------------

Value fn_str(const Arguments& a, Log&, const ast::Location&) {
  std::string out;
  for (const CallArgument& arg : a) arg.value.appendString(out);
  return Value(std::move(out));
}

void appendChr(std::string& out, const Value& v) {
  if (v.isNumber()) {
    double d = v.toDouble();
    if (!(d >= 0) || d >= 18446744073709551616.0) return;
    uint32_t cp = static_cast<uint32_t>(static_cast<uint64_t>(d));
    if (cp == 0 || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return;
    appendUtf8(out, cp);
  } else if (v.isVector()) {
    for (const Value& e : v.vec()) appendChr(out, e);
  } else if (v.isRange()) {
    const RangeValue& r = v.range();
    uint64_t n = r.numValues();
    if (n > 10000000) return;
    for (uint64_t i = 0; i < n; ++i) appendChr(out, Value(r.at(i)));
  }
}

Value fn_chr(const Arguments& a, Log&, const ast::Location&) {
  std::string out;
  for (const CallArgument& arg : a) appendChr(out, arg.value);
  return Value(std::move(out));
}

// The code point of the first character (precondition: valid UTF-8, not empty).
uint32_t firstCodePoint(const std::string& s) {
  unsigned char c = static_cast<unsigned char>(s[0]);
  size_t len = utf8CharLength(c);
  if (len == 1) return c;
  uint32_t cp = c & (0x7F >> len);
  for (size_t i = 1; i < len; ++i) cp = (cp << 6) | (static_cast<unsigned char>(s[i]) & 0x3F);
  return cp;
}

Value fn_ord(const Arguments& a, Log& log, const ast::Location& loc) {
  if (a.empty()) return Value();
  if (a.size() > 1) {
    log.warning(
        "ord() called with " + std::to_string(a.size()) + " arguments, only 1 argument expected",
        loc);
    return Value();
  }
  const Value& v = a[0].value;
  if (!v.isString()) {
    log.warning("ord() argument " + v.toEchoString() + " is not of type string", loc);
    return Value();
  }
  if (!utf8Valid(v.str())) {
    log.warning("ord() argument '" + v.str() + "' is not a valid utf8 string", loc);
    return Value();
  }
  if (v.str().empty()) return Value();
  return Value(static_cast<double>(firstCodePoint(v.str())));
}

// --- search ------------------------------------------------------------------------------------

// The code points of a string, each as a one-code-point string.
std::vector<std::string> codePoints(const std::string& s) {
  std::vector<std::string> out;
  for (size_t i = 0; i < s.size();) {
    size_t len = utf8CharLength(static_cast<unsigned char>(s[i]));
    if (i + len > s.size()) break;
    out.push_back(s.substr(i, len));
    i += len;
  }
  return out;
}

// Does `entry` match a scalar `key`? Vector entries compare their column `column`;
// other entries compare whole, and only when the column is 0.
bool entryMatches(const Value& entry, const Value& key, uint64_t column) {
  if (entry.isVector()) {
    const ValueList& e = entry.vec();
    return column < e.size() && e[column] == key;
  }
  return column == 0 && entry == key;
}

Value fn_search(const Arguments& a, Log& log, const ast::Location& loc) {
  if (a.size() < 2) {
    warnCount("search", log, loc);
    return Value();
  }
  const Value& find = a[0].value;
  const Value& table = a[1].value;
  // A non-number count or column counts as 0, as openscad converts it (0 returns = all).
  int64_t numReturns = 1;
  if (a.size() > 2) {
    double d = a[2].value.isNumber() ? a[2].value.toDouble() : 0;
    numReturns = std::isfinite(d) ? static_cast<int64_t>(d) : 0;
  }
  // The column is an unsigned 32-bit number in openscad: -2 is column 4294967294.
  uint32_t column = 0;
  if (a.size() > 3 && a[3].value.isNumber()) {
    double d = a[3].value.toDouble();
    if (std::isfinite(d) && std::fabs(d) < 9.2e18) {
      column = static_cast<uint32_t>(static_cast<int64_t>(d));
    }
  }
  auto full = [&](size_t count) { return numReturns > 0 && count >= uint64_t(numReturns); };
  ValueList result;

  if (find.isNumber()) {
    if (!table.isVector()) return Value(ValueList{});
    const ValueList& t = table.vec();
    for (size_t j = 0; j < t.size() && !full(result.size()); ++j) {
      if (entryMatches(t[j], find, column)) result.push_back(Value(double(j)));
    }
    return Value(std::move(result));
  }

  if (find.isString()) {
    std::vector<std::string> keys = codePoints(find.str());
    if (table.isString()) {
      std::vector<std::string> chars = codePoints(table.str());
      for (const std::string& key : keys) {
        ValueList matches;
        for (size_t j = 0; j < chars.size() && !full(matches.size()); ++j) {
          if (chars[j] == key) matches.push_back(Value(double(j)));
        }
        if (numReturns == 1) {
          if (!matches.empty()) result.push_back(matches[0]);
        } else {
          result.push_back(Value(std::move(matches)));
        }
      }
      return Value(std::move(result));
    }
    // Any other table is searched as an empty list (every character is "not found").
    const ValueList& t = table.vec();
    for (const std::string& key : keys) {
      ValueList matches;
      for (size_t j = 0; j < t.size() && !full(matches.size()); ++j) {
        const Value& entry = t[j];
        if (!entry.isVector() || entry.vec().size() <= column) {
          log.warning("Invalid entry in search vector at index " + std::to_string(j) +
                          ", required number of values in the entry: " +
                          std::to_string(static_cast<uint32_t>(column + 1)) +
                          ". Invalid entry: " + entry.toEchoString(),
                      loc);
          return Value(ValueList{});
        }
        // A string entry matches when its first character is the key's character.
        const Value& cell = entry.vec()[column];
        if (cell.isString() && !cell.str().empty() && cell.str().compare(0, key.size(), key) == 0 &&
            utf8CharLength(static_cast<unsigned char>(cell.str()[0])) == key.size()) {
          matches.push_back(Value(double(j)));
        }
      }
      if (matches.empty()) log.warning("search term not found: \"" + key + "\"", loc);
      if (numReturns == 1) {
        if (!matches.empty()) result.push_back(matches[0]);
      } else {
        result.push_back(Value(std::move(matches)));
      }
    }
    return Value(std::move(result));
  }

  if (find.isVector()) {
    for (const Value& key : find.vec()) {
      ValueList matches;
      if (table.isVector()) {
        const ValueList& t = table.vec();
        for (size_t j = 0; j < t.size() && !full(matches.size()); ++j) {
          // A vector key matches a whole entry or the entry's column.
          bool match = entryMatches(t[j], key, column) || (key.isVector() && t[j] == key);
          if (match) matches.push_back(Value(double(j)));
        }
      }
      if (numReturns == 1 && !matches.empty()) {
        result.push_back(matches[0]);
      } else {
        result.push_back(Value(std::move(matches)));
      }
    }
    return Value(std::move(result));
  }
  return Value();
}

// --- rands
// -----------------------------------------------------------------------------------------

std::mt19937& randomGenerator() {
  static std::mt19937 generator(static_cast<uint32_t>(
      std::chrono::system_clock::now().time_since_epoch().count() ^ (uint64_t(getpid()) << 16)));
  return generator;
}

std::string fixedNotation(double d) {
  char buf[512];
  std::snprintf(buf, sizeof buf, "%f", d);
  return buf;
}

uint32_t seedFor(double d) {
  // Found by experiment: openscad's generator for seed x is std::mt19937 seeded with x taken
  // modulo the prime 2^31 - 1 as an exact rational (x = m * 2^e, and 2^31 = 1 there), as a
  // signed remainder, then as 32 bits. That is x itself for integral 0 <= x < 2^31 - 1,
  // wraps negative integers (-1 -> 4294967295), and reproduces fractional seeds too
  // (0.5 -> 2^30, 0.001 -> 1393716887).
  if (!std::isfinite(d) || d == 0) return 0;
  const uint64_t p = 2147483647;
  int exponent;
  double fraction = std::frexp(std::fabs(d), &exponent);
  uint64_t m = static_cast<uint64_t>(std::ldexp(fraction, 53));
  int k = ((exponent - 53) % 31 + 31) % 31;
  uint64_t r = (m % p) * ((uint64_t(1) << k) % p) % p;
  int64_t s = d < 0 ? -static_cast<int64_t>(r) : static_cast<int64_t>(r);
  return static_cast<uint32_t>(s);
}

Value fn_rands(const Arguments& a, Log& log, const ast::Location& loc) {
  if (a.size() < 3 || a.size() > 4) {
    warnCount("rands", log, loc);
    return Value();
  }
  // Each argument is checked in turn: a non-number gives undef silently, an infinite bound
  // or count is reset with openscad's warnings.
  const double limit = DBL_MAX / 2;
  double low, high, count;
  if (!a[0].value.getDouble(low)) return Value();
  if (!std::isfinite(low)) {
    log.warning("rands() range min cannot be infinite", loc);
    log.warning("resetting to " + fixedNotation(-limit));
    low = -limit;
  }
  if (!a[1].value.getDouble(high)) return Value();
  if (!std::isfinite(high)) {
    log.warning("rands() range max cannot be infinite", loc);
    log.warning("resetting to " + fixedNotation(limit));
    high = limit;
  }
  if (!a[2].value.getDouble(count)) return Value();
  if (!std::isfinite(count)) {
    log.warning("rands() cannot create an infinite number of results", loc);
    log.warning("resetting number of results to 1");
    count = 1;
  }
  double seed = 0;
  bool seeded = a.size() == 4;
  if (seeded && !a[3].value.getDouble(seed)) return Value();
  uint64_t n = static_cast<uint64_t>(std::min(std::fabs(count), 1e15));
  // openscad would try to allocate anything and hang or run out of memory; we stop at a million
  // results, which still prints (or feeds a loop) in well under a second.
  const uint64_t maxResults = 1000000;
  if (n > maxResults) {
    log.warning("rands() number of results limited to " + std::to_string(maxResults), loc);
    n = maxResults;
  }
  if (seeded) randomGenerator().seed(seedFor(seed));
  if (low > high) std::swap(low, high);
  ValueList out;
  if (low == high) {
    // No draws: the sequence of later unseeded calls is unaffected, as in openscad.
    out.assign(n, Value(low));
    return Value(std::move(out));
  }
  std::uniform_real_distribution<double> distribution(low, high);
  out.reserve(n);
  for (uint64_t i = 0; i < n; ++i) out.push_back(Value(distribution(randomGenerator())));
  return Value(std::move(out));
}

// --- version and type tests ----------------------------------------------------------------------

Value fn_version(const Arguments&, Log&, const ast::Location&) {
  return Value(ValueList{Value(2021.0), Value(1.0), Value(0.0)});
}

// version() ignores its arguments. version_num() is 20210100; version_num(v) turns a
// [major, minor(, patch)] vector into major * 10000 + minor * 100 + patch (undef otherwise).
Value fn_version_num(const Arguments& a, Log&, const ast::Location&) {
  if (a.empty()) return Value(20210100.0);
  const Value& v = a[0].value;
  if (!v.isVector() || v.vec().size() < 2 || v.vec().size() > 3) return Value();
  double parts[3] = {0, 0, 0};
  for (size_t i = 0; i < v.vec().size(); ++i) {
    if (!v.vec()[i].getDouble(parts[i])) return Value();
  }
  return Value(parts[0] * 10000 + parts[1] * 100 + parts[2]);
}

#define SCAD_IS(fname, test)                                                 \
  Value fn_##fname(const Arguments& a, Log& log, const ast::Location& loc) { \
    if (a.size() != 1) {                                                     \
      warnCount(#fname, log, loc);                                           \
      return Value();                                                        \
    }                                                                        \
    const Value& v = a[0].value;                                             \
    return Value(bool(test));                                                \
  }

SCAD_IS(is_undef, v.isUndef())
SCAD_IS(is_bool, v.isBool())
SCAD_IS(is_num, v.isNumber() && !std::isnan(v.toDouble()))
SCAD_IS(is_string, v.isString())
SCAD_IS(is_list, v.isVector())
SCAD_IS(is_function, v.isFunction())

#undef SCAD_IS

// DXF files are not supported; openscad's messages for positional arguments and for a file
// it cannot open (the `file` argument printed as str() prints it).
Value dxfFunction(const char* name, const Arguments& a, Log& log, const ast::Location& loc) {
  std::string file;
  for (const CallArgument& arg : a) {
    if (arg.name.empty()) {
      log.warning(std::string(name) + "(..., =...) is not supported", loc);
    } else if (arg.name == "file") {
      file = arg.value.toString();
    }
  }
  log.warning("Can't open DXF file '" + file + "'!", loc);
  return Value();
}

Value fn_dxf_dim(const Arguments& a, Log& log, const ast::Location& loc) {
  return dxfFunction("dxf_dim", a, log, loc);
}

Value fn_dxf_cross(const Arguments& a, Log& log, const ast::Location& loc) {
  return dxfFunction("dxf_cross", a, log, loc);
}

const std::unordered_map<std::string, BuiltinFunction>& functionTable() {
  static const std::unordered_map<std::string, BuiltinFunction> table = {
      {"abs", fn_abs},
      {"sign", fn_sign},
      {"sin", fn_sin},
      {"cos", fn_cos},
      {"tan", fn_tan},
      {"asin", fn_asin},
      {"acos", fn_acos},
      {"atan", fn_atan},
      {"atan2", fn_atan2},
      {"floor", fn_floor},
      {"ceil", fn_ceil},
      {"round", fn_round},
      {"sqrt", fn_sqrt},
      {"pow", fn_pow},
      {"exp", fn_exp},
      {"ln", fn_ln},
      {"log", fn_log},
      {"min", fn_min},
      {"max", fn_max},
      {"norm", fn_norm},
      {"cross", fn_cross},
      {"len", fn_len},
      {"concat", fn_concat},
      {"lookup", fn_lookup},
      {"str", fn_str},
      {"chr", fn_chr},
      {"ord", fn_ord},
      {"search", fn_search},
      {"rands", fn_rands},
      {"version", fn_version},
      {"version_num", fn_version_num},
      {"is_undef", fn_is_undef},
      {"is_bool", fn_is_bool},
      {"is_num", fn_is_num},
      {"is_string", fn_is_string},
      {"is_list", fn_is_list},
      {"is_function", fn_is_function},
      {"dxf_dim", fn_dxf_dim},
      {"dxf_cross", fn_dxf_cross},
  };
  return table;
}

}  // namespace

BuiltinFunction findBuiltinFunction(const std::string& name) {
  const auto& table = functionTable();
  auto it = table.find(name);
  return it == table.end() ? nullptr : it->second;
}

void seedRandomGenerator(uint32_t seed) { randomGenerator().seed(seed); }

// --- inverse trigonometry in degrees
// ---------------------------------------------------------------

double asin_degrees(double x) {
  static const double halfSqrt3 = std::sqrt(3.0) / 2;
  if (x == 0.5) return 30;
  if (x == -0.5) return -30;
  if (x == M_SQRT1_2) return 45;
  if (x == -M_SQRT1_2) return -45;
  if (x == halfSqrt3) return 60;
  if (x == -halfSqrt3) return -60;
  if (x == 1) return 90;
  if (x == -1) return -90;
  return std::asin(x) * (180.0 / M_PI);
}

double acos_degrees(double x) {
  static const double halfSqrt3 = std::sqrt(3.0) / 2;
  if (x == 0.5) return 60;
  if (x == -0.5) return 120;
  if (x == M_SQRT1_2) return 45;
  if (x == -M_SQRT1_2) return 135;
  if (x == halfSqrt3) return 30;
  if (x == -halfSqrt3) return 150;
  if (x == 0) return 90;
  if (x == 1) return 0;
  if (x == -1) return 180;
  return std::acos(x) * (180.0 / M_PI);
}

double atan_degrees(double x) {
  static const double sqrt3 = std::sqrt(3.0);
  static const double thirdSqrt3 = sqrt3 / 3;
  if (x == 1) return 45;
  if (x == -1) return -45;
  if (x == sqrt3) return 60;
  if (x == -sqrt3) return -60;
  if (x == thirdSqrt3) return 30;
  if (x == -thirdSqrt3) return -30;
  if (std::isinf(x)) return x > 0 ? 90 : -90;
  return std::atan(x) * (180.0 / M_PI);
}

double atan2_degrees(double y, double x) {
  static const double sqrt3 = std::sqrt(3.0);
  double ay = std::fabs(y), ax = std::fabs(x);
  if (std::isfinite(ax) && std::isfinite(ay) && ax != 0 && ay != 0) {
    // First-octant angle exact for the 30/45/60 families, then placed in its quadrant.
    double base = -1;
    if (ay == ax) {
      base = 45;
    } else if (ax == sqrt3 * ay) {
      base = 30;
    } else if (ay == sqrt3 * ax) {
      base = 60;
    }
    if (base >= 0) {
      double angle = x > 0 ? base : 180 - base;
      return y > 0 ? angle : -angle;
    }
  }
  return std::atan2(y, x) * (180.0 / M_PI);
}

}  // namespace scad
