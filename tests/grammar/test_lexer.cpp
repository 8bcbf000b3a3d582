// Tokens: numbers, identifiers, keywords, strings with every escape, comments.
#include <gtest/gtest.h>

#include <cmath>

#include "ast_print.h"
#include "test_util.h"

namespace scad::test {
namespace {

// Code points of a UTF-8 string (the string test data is valid UTF-8 once decoded).
std::vector<long> codePoints(const std::string& s) {
  std::vector<long> out;
  for (size_t i = 0; i < s.size();) {
    unsigned char c = s[i];
    int n = c < 0x80 ? 1 : c < 0xE0 ? 2 : c < 0xF0 ? 3 : 4;
    long cp = n == 1 ? c : c & (0x7F >> n);
    for (int k = 1; k < n && i + k < s.size(); ++k) cp = (cp << 6) | (s[i + k] & 0x3F);
    out.push_back(cp);
    i += n;
  }
  return out;
}

std::string numberList(const std::vector<long>& v) {
  std::string s = "[";
  for (size_t i = 0; i < v.size(); ++i) {
    ast::Expr e;
    e.kind = ast::ExprKind::Number;
    e.number = static_cast<double>(v[i]);
    s += (i ? ", " : "") + printExpr(e);
  }
  return s + "]";
}

// data/strings.scad: `echo([for (c = "...") ord(c)])` per line; openscad's output lists the
// code points it decoded. Ours must decode every literal to the same code points.
TEST(Lexer, StringEscapesMatchOpenscad) {
  std::string dir = dataDir();
  ast::ParseResult r = ast::parseFile(dir + "/strings.scad");
  ASSERT_TRUE(r.file);
  std::vector<std::string> expected = splitLines(readFile(dir + "/strings.expected.echo"));
  const auto& children = r.file->scope.children;
  ASSERT_EQ(children.size(), expected.size());
  ASSERT_GE(children.size(), 10u);
  for (size_t i = 0; i < children.size(); ++i) {
    // echo([for (c = STRING) ord(c)])
    const auto& vec = children[i]->args.at(0).expr;
    const auto& forExpr = vec->operands.at(0);
    ASSERT_EQ(forExpr->kind, ast::ExprKind::LcFor);
    const auto& str = forExpr->args.at(0).expr;
    ASSERT_EQ(str->kind, ast::ExprKind::String);
    // openscad's echo file starts with the backslashes flex echoed for unknown escapes.
    std::string want = expected[i].substr(expected[i].find("ECHO: "));
    EXPECT_EQ("ECHO: " + numberList(codePoints(str->text)), want) << "line " << i + 3;
  }
}

TEST(Lexer, StringExpectedFileIsCurrent) {
  if (!haveOpenscad()) GTEST_SKIP() << "openscad not on PATH";
  std::string dir = dataDir();
  EXPECT_EQ(runOpenscad(dir, "strings.scad"), readFile(dir + "/strings.expected.echo"));
}

TEST(Lexer, EscapesDecodeToUtf8Bytes) {
  auto e = parseExpr(R"("\u00e9\U01F600\x41\x00")");
  ASSERT_TRUE(e);
  EXPECT_EQ(e->text,
            "\xC3\xA9\xF0\x9F\x98\x80"
            "A ");
  e = parseExpr(R"("a\qb\\\"")");
  EXPECT_EQ(e->text, "aqb\\\"");
  // Bytes that are not UTF-8 pass through a string unchanged.
  e = parseExpr("\"\xff\xfe\"");
  EXPECT_EQ(e->text, "\xff\xfe");
}

TEST(Lexer, NumberForms) {
  struct Case {
    const char* text;
    double value;
  };
  // The value each form denotes (openscad converts with the C library, like strtod).
  const Case cases[] = {{"0", 0},
                        {"7", 7},
                        {"00012", 12},
                        {"1.5", 1.5},
                        {"1.", 1},
                        {".5", 0.5},
                        {"1e3", 1000},
                        {"1E3", 1000},
                        {"1e+3", 1000},
                        {"1e-3", 0.001},
                        {"2.5e2", 250},
                        {".5e1", 5},
                        {"7.e1", 70},
                        {"1e-999", 0},
                        {"123456789012", 123456789012.0},
                        {"4.9e-324", 4.9e-324}};
  for (const auto& c : cases) {
    auto e = parseExpr(c.text);
    ASSERT_TRUE(e) << c.text;
    EXPECT_EQ(e->kind, ast::ExprKind::Number) << c.text;
    EXPECT_EQ(e->number, c.value) << c.text;
  }
  EXPECT_EQ(parseExpr("0.1")->number, 0.1);
}

TEST(Lexer, NumberTooLargeIsDropped) {
  // openscad's conversion of 1e999 fails and the token vanishes: echo(1e999) is echo().
  auto file = parseOk("echo(1e999);");
  ASSERT_TRUE(file);
  EXPECT_TRUE(file->scope.children[0]->args.empty());
  EXPECT_FALSE(ast::parseText("x = 1e999;", "t.scad").file);
}

TEST(Lexer, IdentifiersIncludingDigitLeading) {
  // The identifier pattern $?[a-zA-Z0-9_]+ competes with numbers by longest match; a tie
  // goes to the number.
  for (const char* name : {"a", "_", "a_1", "$fn", "$_", "$0", "2D", "3d_thing", "1e3x", "0x10",
                           "1e", "12abc", "modulex", "iff", "true_", "undefined", "each1"}) {
    auto e = parseExpr(name);
    ASSERT_TRUE(e) << name;
    EXPECT_EQ(e->kind, ast::ExprKind::Identifier) << name;
    EXPECT_EQ(e->text, name);
  }
  // "1.5e" is the number 1.5 followed by the identifier e: a syntax error.
  EXPECT_FALSE(ast::parseText("x = 1.5e;", "t.scad").file);
  // "a.1" is a, then the number .1.
  EXPECT_FALSE(ast::parseText("x = a.1;", "t.scad").file);
}

TEST(Lexer, Keywords) {
  EXPECT_EQ(parseExpr("true")->kind, ast::ExprKind::Bool);
  EXPECT_TRUE(parseExpr("true")->boolValue);
  EXPECT_FALSE(parseExpr("false")->boolValue);
  EXPECT_EQ(parseExpr("undef")->kind, ast::ExprKind::Undef);
  for (const char* kw : {"module", "function", "if", "else", "let", "assert", "echo", "for", "each",
                         "true", "false", "undef"}) {
    EXPECT_FALSE(ast::parseText(std::string(kw) + " = 1;", "t.scad").file) << kw;
  }
  // Not keywords: ordinary names.
  for (const char* name : {"intersection_for", "children", "assign", "include", "use", "render",
                           "import", "let_", "PI"}) {
    EXPECT_TRUE(ast::parseText(std::string(name) + " = 1;", "t.scad").file) << name;
  }
}

TEST(Lexer, Comments) {
  auto file = parseOk(
      "// line comment\n"
      "a = 1; /* block\n"
      "   comment */ b = 2;\n"
      "/**/ c = /* inside */ 3; /* * / ** */\n"
      "d = 4; // no newline at end");
  ASSERT_TRUE(file);
  const auto& a = file->scope.assignments;
  ASSERT_EQ(a.size(), 4u);
  EXPECT_EQ(a[1].name, "b");
  EXPECT_EQ(a[1].loc.firstLine, 3);
  EXPECT_EQ(a[2].name, "c");
  EXPECT_EQ(a[2].expr->number, 3);
  EXPECT_EQ(a[3].loc.firstLine, 5);
  // A comment inside a string is string content.
  EXPECT_EQ(parseExpr("\"// x /* y */\"")->text, "// x /* y */");
}

TEST(Lexer, OperatorTokens) {
  // Two-character operators are single tokens; their halves alone are other operators.
  EXPECT_EQ(parseExpr("a<=b")->op, ast::Op::LessEqual);
  EXPECT_EQ(parseExpr("a>=b")->op, ast::Op::GreaterEqual);
  EXPECT_EQ(parseExpr("a==b")->op, ast::Op::Equal);
  EXPECT_EQ(parseExpr("a!=b")->op, ast::Op::NotEqual);
  EXPECT_EQ(parseExpr("a&&b")->op, ast::Op::And);
  EXPECT_EQ(parseExpr("a||b")->op, ast::Op::Or);
  EXPECT_FALSE(ast::parseText("x = a < = b;", "t.scad").file);
  EXPECT_FALSE(ast::parseText("x = a & b;", "t.scad").file);
  EXPECT_FALSE(ast::parseText("x = a | b;", "t.scad").file);
}

}  // namespace
}  // namespace scad::test
