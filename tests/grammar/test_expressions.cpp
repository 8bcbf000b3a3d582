// Precedence, associativity and every expression form, checked against openscad's own parse:
// data/expressions.scad holds `echo(function() E, ...)` lines and
// data/expressions.expected.echo what openscad 2021.01 prints for them, which spells out
// every implicit parenthesis. Our AST, printed the same way, must give the same lines.
#include <gtest/gtest.h>

#include "ast_print.h"
#include "test_util.h"

namespace scad::test {
namespace {

std::vector<std::string> printEchoLines(const ast::File& file) {
  std::vector<std::string> lines;
  for (const auto& inst : file.scope.children) {
    EXPECT_EQ(inst->name, "echo");
    std::string line = "ECHO: ";
    for (size_t i = 0; i < inst->args.size(); ++i) {
      if (i) line += ", ";
      line += printExpr(*inst->args[i].expr);
    }
    lines.push_back(line);
  }
  return lines;
}

TEST(Expressions, ParseTreesMatchOpenscad) {
  std::string dir = dataDir();
  ast::ParseResult r = ast::parseFile(dir + "/expressions.scad");
  ASSERT_TRUE(r.file);
  EXPECT_TRUE(r.messages.empty());
  std::vector<std::string> ours = printEchoLines(*r.file);
  std::vector<std::string> expected = splitLines(readFile(dir + "/expressions.expected.echo"));
  ASSERT_GE(expected.size(), 50u);
  ASSERT_EQ(ours.size(), expected.size());
  for (size_t i = 0; i < ours.size(); ++i) EXPECT_EQ(ours[i], expected[i]) << "echo #" << i + 1;
}

// The committed expected file must still be what openscad prints (a stale file could hide a
// difference).
TEST(Expressions, ExpectedFileIsCurrent) {
  if (!haveOpenscad()) GTEST_SKIP() << "openscad not on PATH";
  std::string dir = dataDir();
  EXPECT_EQ(runOpenscad(dir, "expressions.scad"), readFile(dir + "/expressions.expected.echo"));
}

TEST(Expressions, KindsAndOperators) {
  auto e = parseExpr("a + b * c");
  ASSERT_TRUE(e);
  EXPECT_EQ(e->kind, ast::ExprKind::Binary);
  EXPECT_EQ(e->op, ast::Op::Add);
  ASSERT_EQ(e->operands.size(), 2u);
  EXPECT_EQ(e->operands[1]->op, ast::Op::Multiply);

  e = parseExpr("-2^2");
  ASSERT_TRUE(e);
  EXPECT_EQ(e->kind, ast::ExprKind::Unary);
  EXPECT_EQ(e->op, ast::Op::Negate);
  EXPECT_EQ(e->operands[0]->op, ast::Op::Power);

  e = parseExpr("!a");
  EXPECT_EQ(e->op, ast::Op::Not);
  // openscad drops a unary plus at parse time (+"a" is "a", not undef).
  e = parseExpr("+a");
  EXPECT_EQ(e->kind, ast::ExprKind::Identifier);

  e = parseExpr("a ? b : c");
  EXPECT_EQ(e->kind, ast::ExprKind::Ternary);
  EXPECT_EQ(e->operands.size(), 3u);

  e = parseExpr("a < b == c <= d");
  EXPECT_EQ(e->op, ast::Op::Equal);
  EXPECT_EQ(e->operands[0]->op, ast::Op::Less);
  EXPECT_EQ(e->operands[1]->op, ast::Op::LessEqual);
  e = parseExpr("a > b != c >= d");
  EXPECT_EQ(e->op, ast::Op::NotEqual);
  EXPECT_EQ(e->operands[0]->op, ast::Op::Greater);
  EXPECT_EQ(e->operands[1]->op, ast::Op::GreaterEqual);
  e = parseExpr("a || b && c");
  EXPECT_EQ(e->op, ast::Op::Or);
  EXPECT_EQ(e->operands[1]->op, ast::Op::And);
  e = parseExpr("a - b / c % d");
  EXPECT_EQ(e->op, ast::Op::Subtract);
  EXPECT_EQ(e->operands[1]->op, ast::Op::Modulo);
  EXPECT_EQ(e->operands[1]->operands[0]->op, ast::Op::Divide);
}

TEST(Expressions, PostfixShapes) {
  auto e = parseExpr("f(1, b = 2)[3].y");
  ASSERT_TRUE(e);
  EXPECT_EQ(e->kind, ast::ExprKind::Member);
  EXPECT_EQ(e->text, "y");
  auto index = e->operands[0];
  EXPECT_EQ(index->kind, ast::ExprKind::Index);
  auto call = index->operands[0];
  EXPECT_EQ(call->kind, ast::ExprKind::Call);
  EXPECT_EQ(call->operands[0]->text, "f");
  ASSERT_EQ(call->args.size(), 2u);
  EXPECT_EQ(call->args[0].name, "");
  EXPECT_EQ(call->args[1].name, "b");
  EXPECT_EQ(call->args[1].expr->number, 2);
}

TEST(Expressions, RangesAndVectors) {
  auto e = parseExpr("[1 : 2]");
  EXPECT_EQ(e->kind, ast::ExprKind::Range);
  EXPECT_EQ(e->operands.size(), 2u);
  e = parseExpr("[1 : 0.5 : 2]");
  EXPECT_EQ(e->kind, ast::ExprKind::Range);
  ASSERT_EQ(e->operands.size(), 3u);
  EXPECT_EQ(e->operands[1]->number, 0.5);
  e = parseExpr("[1, [2], []]");
  EXPECT_EQ(e->kind, ast::ExprKind::Vector);
  ASSERT_EQ(e->operands.size(), 3u);
  EXPECT_EQ(e->operands[1]->kind, ast::ExprKind::Vector);
  EXPECT_TRUE(e->operands[2]->operands.empty());
}

TEST(Expressions, ListComprehensionShapes) {
  // Several for variables become nested LcFor nodes with one variable each, as openscad
  // builds them (its printout shows the nesting).
  auto e = parseExpr("[for (i = a, j = b) if (i) each j else let (k = 1) k, 5]");
  ASSERT_TRUE(e);
  ASSERT_EQ(e->kind, ast::ExprKind::Vector);
  ASSERT_EQ(e->operands.size(), 2u);
  auto outer = e->operands[0];
  EXPECT_EQ(outer->kind, ast::ExprKind::LcFor);
  ASSERT_EQ(outer->args.size(), 1u);
  EXPECT_EQ(outer->args[0].name, "i");
  auto inner = outer->operands[0];
  EXPECT_EQ(inner->kind, ast::ExprKind::LcFor);
  EXPECT_EQ(inner->args[0].name, "j");
  auto cond = inner->operands[0];
  EXPECT_EQ(cond->kind, ast::ExprKind::LcIf);
  ASSERT_EQ(cond->operands.size(), 3u);
  EXPECT_EQ(cond->operands[1]->kind, ast::ExprKind::LcEach);
  // `let (k = 1) k` after else is an expression let: an LcLet needs a comprehension body.
  EXPECT_EQ(cond->operands[2]->kind, ast::ExprKind::Let);

  e = parseExpr("[let (k = 1) for (i = k) i]");
  EXPECT_EQ(e->operands[0]->kind, ast::ExprKind::LcLet);
  EXPECT_EQ(e->operands[0]->operands[0]->kind, ast::ExprKind::LcFor);

  e = parseExpr("[for (i = 0, j = 1; i < 3; i = i + 1, j = j * 2) [i, j]]");
  auto c = e->operands[0];
  EXPECT_EQ(c->kind, ast::ExprKind::LcForC);
  ASSERT_EQ(c->args.size(), 2u);
  ASSERT_EQ(c->args2.size(), 2u);
  EXPECT_EQ(c->args2[1].name, "j");
  ASSERT_EQ(c->operands.size(), 2u);
  EXPECT_EQ(c->operands[0]->op, ast::Op::Less);
  EXPECT_EQ(c->operands[1]->kind, ast::ExprKind::Vector);

  e = parseExpr("[each (for (i = a) i)]");
  EXPECT_EQ(e->operands[0]->kind, ast::ExprKind::LcEach);
  EXPECT_TRUE(e->operands[0]->operands[0]->parenthesized);
}

TEST(Expressions, PrefixForms) {
  auto e = parseExpr("function(x, y = 2) x + y");
  ASSERT_EQ(e->kind, ast::ExprKind::FunctionLiteral);
  ASSERT_EQ(e->args.size(), 2u);
  EXPECT_EQ(e->args[0].name, "x");
  EXPECT_FALSE(e->args[0].expr);
  EXPECT_EQ(e->args[1].expr->number, 2);
  EXPECT_EQ(e->operands[0]->op, ast::Op::Add);

  e = parseExpr("assert(a)");
  EXPECT_EQ(e->kind, ast::ExprKind::Assert);
  EXPECT_TRUE(e->operands.empty());
  e = parseExpr("echo(a, b = 1) c");
  EXPECT_EQ(e->kind, ast::ExprKind::Echo);
  EXPECT_EQ(e->args.size(), 2u);
  EXPECT_EQ(e->operands.size(), 1u);
  e = parseExpr("let(a = 1) a");
  EXPECT_EQ(e->kind, ast::ExprKind::Let);
  EXPECT_EQ(e->args[0].name, "a");
  e = parseExpr("(a)");
  EXPECT_TRUE(e->parenthesized);
  EXPECT_FALSE(parseExpr("a")->parenthesized);
}

}  // namespace
}  // namespace scad::test
