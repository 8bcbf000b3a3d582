// Unit tests of the scad_values C++ API: what echo output cannot show (sharing, counts,
// ranges, the reporter's location suffix). openscad-visible behaviour is covered by
// value_oracle_test.cpp against openscad's own output.
#include "value.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <limits>

#include "builtin_functions.h"
#include "log.h"

namespace {

using scad::Value;
using scad::ValueList;

struct Captured {
  std::vector<std::pair<scad::Severity, std::string>> lines;
  scad::Log log{[this](scad::Severity s, const std::string& l) { lines.push_back({s, l}); }};
};

scad::ast::Location at(const std::string& file, int line) {
  scad::ast::Location loc;
  loc.file = std::make_shared<const std::string>(file);
  loc.firstLine = loc.lastLine = line;
  return loc;
}

TEST(Value, CopiesShareThePayload) {
  Value v(ValueList{Value(1.0), Value("a")});
  Value copy = v;
  EXPECT_EQ(&v.vec(), &copy.vec());
  Value s(std::string(1000, 'x'));
  Value t = s;
  EXPECT_EQ(&s.str(), &t.str());
  EXPECT_EQ(v.vecPtr().get(), copy.vecPtr().get());
}

TEST(Value, Truthiness) {
  EXPECT_FALSE(Value().toBool());
  EXPECT_FALSE(Value(0.0).toBool());
  EXPECT_FALSE(Value(-0.0).toBool());
  EXPECT_TRUE(Value(std::nan("")).toBool());  // openscad: !(0/0) is false
  EXPECT_FALSE(Value("").toBool());
  EXPECT_TRUE(Value("0").toBool());
  EXPECT_FALSE(Value(ValueList{}).toBool());
  EXPECT_TRUE(Value(ValueList{Value(0.0)}).toBool());
  EXPECT_TRUE(Value(scad::RangeValue{0, 1, 0}).toBool());
  EXPECT_FALSE(Value(false).toBool());
}

TEST(Value, TypeNamesAsInWarnings) {
  EXPECT_STREQ(Value().typeName(), "undefined");
  EXPECT_STREQ(Value(true).typeName(), "bool");
  EXPECT_STREQ(Value(1).typeName(), "number");
  EXPECT_STREQ(Value("s").typeName(), "string");
  EXPECT_STREQ(Value(ValueList{}).typeName(), "vector");
  EXPECT_STREQ(Value(scad::RangeValue{}).typeName(), "range");
  EXPECT_STREQ(Value(scad::FunctionValue{}).typeName(), "function");
}

TEST(Value, LengthCountsCodePoints) {
  EXPECT_EQ(Value("héllo").length(), 5u);
  EXPECT_EQ(Value("😀€").length(), 2u);
  EXPECT_EQ(Value("").length(), 0u);
  EXPECT_EQ(Value(ValueList{Value(), Value()}).length(), 2u);
  EXPECT_EQ(Value(3.0).length(), 0u);
  EXPECT_TRUE(Value("abc").isAscii());
  EXPECT_FALSE(Value("é").isAscii());
}

TEST(Value, GetDoubleOnlyForNumbers) {
  double d = 5;
  EXPECT_FALSE(Value(true).getDouble(d));
  EXPECT_FALSE(Value("1").getDouble(d));
  EXPECT_TRUE(Value(2.5).getDouble(d));
  EXPECT_EQ(d, 2.5);
}

TEST(Value, EqualityOfFunctionsIsIdentity) {
  Value f(scad::FunctionValue{});
  Value g = f;
  EXPECT_TRUE(f == g);
  EXPECT_FALSE(f == Value(scad::FunctionValue{}));
}

TEST(Value, EchoAndStrText) {
  Value v(ValueList{Value("a"), Value(1.5), Value(), Value(true), Value(ValueList{})});
  EXPECT_EQ(v.toEchoString(), "[\"a\", 1.5, undef, true, []]");
  EXPECT_EQ(Value("q\"").toEchoString(), "\"q\"\"");
  EXPECT_EQ(Value("q").toString(), "q");
  EXPECT_EQ(Value(scad::RangeValue{0, 0.5, 2}).toEchoString(), "[0 : 0.5 : 2]");
}

TEST(Range, NumValuesAsOpenscadCounts) {
  using R = scad::RangeValue;
  EXPECT_EQ((R{0, 1, 10}).numValues(), 11u);
  EXPECT_EQ((R{0, 0.1, 0.3}).numValues(), 4u);  // openscad: [0, 0.1, 0.2, 0.3]
  EXPECT_EQ((R{0, 0.7, 2.1}).numValues(), 4u);
  EXPECT_EQ((R{1, -0.1, 0.3}).numValues(), 8u);
  EXPECT_EQ((R{5, 1, 0}).numValues(), 0u);
  EXPECT_EQ((R{0, -1, 1}).numValues(), 0u);
  EXPECT_EQ((R{1, 0, 1}).numValues(), 1u);
  EXPECT_EQ((R{0, INFINITY, 1}).numValues(), 1u);
  EXPECT_EQ((R{0, 0, 1}).numValues(), 4294967295u);  // "too many elements (4294967295)"
  EXPECT_EQ((R{0, 1, INFINITY}).numValues(), 4294967295u);
  EXPECT_EQ((R{std::nan(""), 1, 2}).numValues(), 0u);
  EXPECT_EQ((R{0, 1, 1e6}).numValues(), 1000001u);
  EXPECT_GT((R{0, 1, 1e10}).numValues(), 4294967295u);
}

TEST(Number, Format) {
  EXPECT_EQ(scad::formatNumber(1.0 / 3), "0.333333");
  EXPECT_EQ(scad::formatNumber(-0.0), "0");
  EXPECT_EQ(scad::formatNumber(1e6), "1e+6");
  EXPECT_EQ(scad::formatNumber(999999), "999999");
  EXPECT_EQ(scad::formatNumber(-999999), "-999999");
  EXPECT_EQ(scad::formatNumber(1e-5), "0.00001");
  EXPECT_EQ(scad::formatNumber(1e-6), "1e-6");
  EXPECT_EQ(scad::formatNumber(INFINITY), "inf");
  EXPECT_EQ(scad::formatNumber(-INFINITY), "-inf");
  EXPECT_EQ(scad::formatNumber(std::nan("")), "nan");
  std::string s = "x=";
  scad::appendNumber(s, 12.5);
  EXPECT_EQ(s, "x=12.5");
}

TEST(Log, PrefixesAndCounts) {
  Captured c;
  auto loc = at("/a/b/main.scad", 7);
  c.log.setMainDirectory("/a/b");
  c.log.echo("1");
  c.log.warning("w", loc);
  c.log.message(scad::Severity::Error, "e", &loc);
  c.log.message(scad::Severity::Trace, "t");
  c.log.message(scad::Severity::Deprecated, "d");
  c.log.message(scad::Severity::Plain, "p");
  ASSERT_EQ(c.lines.size(), 6u);
  EXPECT_EQ(c.lines[0].second, "ECHO: 1");
  EXPECT_EQ(c.lines[1].second, "WARNING: w in file main.scad, line 7");
  EXPECT_EQ(c.lines[2].second, "ERROR: e in file main.scad, line 7");
  EXPECT_EQ(c.lines[3].second, "TRACE: t");
  EXPECT_EQ(c.lines[4].second, "DEPRECATED: d");
  EXPECT_EQ(c.lines[5].second, "p");
  EXPECT_EQ(c.log.warningCount(), 1);
  EXPECT_EQ(c.log.errorCount(), 1);
}

// openscad 2021.01: a file included from a subfolder prints "inner/inc.scad", one outside the
// main folder "../v/sub/inner/inc.scad"; a `use`d library prints relative to its own folder.
TEST(Log, FileNamesRelativeToTheMainFolder) {
  Captured c;
  c.log.setMainDirectory("/tmp/w");
  EXPECT_EQ(c.log.locationSuffix(at("/tmp/w/m.scad", 2)), " in file m.scad, line 2");
  EXPECT_EQ(c.log.locationSuffix(at("/tmp/w/inner/inc.scad", 1)),
            " in file inner/inc.scad, line 1");
  EXPECT_EQ(c.log.locationSuffix(at("/tmp/v/sub/inner/inc.scad", 1)),
            " in file ../v/sub/inner/inc.scad, line 1");
  EXPECT_EQ(c.log.locationSuffix(at("rel/x.scad", 3)), " in file rel/x.scad, line 3");
  c.log.setFileDirectory("/tmp/v/sub/lib.scad", "/tmp/v/sub");
  EXPECT_EQ(c.log.locationSuffix(at("/tmp/v/sub/lib.scad", 1)), " in file lib.scad, line 1");
  EXPECT_EQ(c.log.locationSuffix(scad::ast::Location{}), "");
}

TEST(Builtins, LookupByName) {
  for (const char* name :
       {"abs",     "sign",        "sin",         "cos",      "tan",     "asin",   "acos",
        "atan",    "atan2",       "floor",       "ceil",     "round",   "sqrt",   "pow",
        "exp",     "ln",          "log",         "min",      "max",     "norm",   "cross",
        "len",     "concat",      "lookup",      "str",      "chr",     "ord",    "search",
        "rands",   "version",     "version_num", "is_undef", "is_bool", "is_num", "is_string",
        "is_list", "is_function", "dxf_dim",     "dxf_cross"}) {
    EXPECT_NE(scad::findBuiltinFunction(name), nullptr) << name;
  }
  EXPECT_EQ(scad::findBuiltinFunction("parent_module"), nullptr);  // the evaluator's
  EXPECT_EQ(scad::findBuiltinFunction("cube"), nullptr);
}

TEST(Builtins, RandsSeededSequencesAndRange) {
  Captured c;
  auto loc = at("/x.scad", 1);
  auto rands = scad::findBuiltinFunction("rands");
  scad::Arguments a{{"", Value(-2.0)}, {"", Value(3.0)}, {"", Value(1000.0)}, {"", Value(9.0)}};
  Value r1 = rands(a, c.log, loc);
  Value r2 = rands(a, c.log, loc);
  ASSERT_EQ(r1.vec().size(), 1000u);
  EXPECT_TRUE(r1 == r2);
  for (const Value& v : r1.vec()) {
    EXPECT_GE(v.toDouble(), -2.0);
    EXPECT_LE(v.toDouble(), 3.0);
  }
  // Unseeded calls continue the last seeded sequence (openscad 2021.01's sticky seed).
  scad::Arguments seeded{{"", Value(0.0)}, {"", Value(1.0)}, {"", Value(2.0)}, {"", Value(5.0)}};
  scad::Arguments unseeded{{"", Value(0.0)}, {"", Value(1.0)}, {"", Value(2.0)}};
  Value four =
      rands({{"", Value(0.0)}, {"", Value(1.0)}, {"", Value(4.0)}, {"", Value(5.0)}}, c.log, loc);
  rands(seeded, c.log, loc);
  Value next = rands(unseeded, c.log, loc);
  EXPECT_TRUE(next.vec()[0] == four.vec()[2]);
  EXPECT_TRUE(next.vec()[1] == four.vec()[3]);
  EXPECT_TRUE(c.lines.empty());
}

TEST(Builtins, ArgumentNamesAreIgnored) {
  Captured c;
  auto loc = at("/x.scad", 1);
  Value v = scad::findBuiltinFunction("atan2")({{"x", Value(1.0)}, {"y", Value(0.0)}}, c.log, loc);
  EXPECT_EQ(v.toDouble(), 90.0);  // openscad: atan2(x=1, y=0) is 90
}

TEST(Builtins, StrIsFastEnough) {
  // str() of a long list of numbers is on the hot path of string-building programs.
  Captured c;
  auto loc = at("/x.scad", 1);
  ValueList list;
  for (int i = 0; i < 200000; ++i) list.push_back(Value(i * 0.37));
  Value v(std::move(list));
  auto start = std::chrono::steady_clock::now();
  Value s = scad::findBuiltinFunction("str")({{"", v}}, c.log, loc);
  double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_GT(s.str().size(), 200000u);
  EXPECT_LT(seconds, 5.0);  // generous: the machine is shared
}

TEST(Trig, ExactAtSpecialAngles) {
  EXPECT_EQ(scad::sin_degrees(30), 0.5);
  EXPECT_EQ(scad::cos_degrees(60), 0.5);
  EXPECT_EQ(scad::cos_degrees(90), 0.0);
  EXPECT_EQ(scad::tan_degrees(45), 1.0);
  EXPECT_EQ(scad::sin_degrees(-180), 0.0);
  EXPECT_TRUE(std::signbit(scad::sin_degrees(-180)));  // openscad: 1/sin(-180) is -inf
  EXPECT_EQ(scad::sin_degrees(390), 0.5);
  EXPECT_TRUE(std::isnan(scad::sin_degrees(1e19)));  // openscad prints nan
  EXPECT_EQ(scad::asin_degrees(0.5), 30.0);
  EXPECT_EQ(scad::acos_degrees(0.5), 60.0);
  EXPECT_EQ(scad::atan2_degrees(1, std::sqrt(3.0)), 30.0);
}

}  // namespace
