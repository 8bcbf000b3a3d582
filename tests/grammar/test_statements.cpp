// Statement shapes: assignments, definitions, instantiations, if/else, modifiers, blocks,
// and the locations (1-based line and column; lastColumn is one past the last character)
// every node carries.
#include <gtest/gtest.h>

#include "ast_print.h"
#include "test_util.h"

namespace scad::test {
namespace {

void expectSpan(const ast::Location& loc, int l1, int c1, int l2, int c2) {
  EXPECT_EQ(loc.firstLine, l1);
  EXPECT_EQ(loc.firstColumn, c1);
  EXPECT_EQ(loc.lastLine, l2);
  EXPECT_EQ(loc.lastColumn, c2);
}

TEST(Statements, AssignmentsWithLocations) {
  auto file = parseOk("a = 1;\n  bb = a + 2;\n");
  ASSERT_TRUE(file);
  const auto& as = file->scope.assignments;
  ASSERT_EQ(as.size(), 2u);
  EXPECT_EQ(as[0].name, "a");
  expectSpan(as[0].loc, 1, 1, 1, 7);
  EXPECT_EQ(as[1].name, "bb");
  expectSpan(as[1].loc, 2, 3, 2, 14);
  expectSpan(as[1].expr->loc, 2, 8, 2, 13);
  expectSpan(as[1].expr->operands[1]->loc, 2, 12, 2, 13);
  EXPECT_EQ(as[1].loc.fileName(), "test.scad");
  EXPECT_EQ(as[0].loc.file, as[1].loc.file);  // one shared name per file
}

TEST(Statements, DuplicatesAreKeptInOrder) {
  auto file = parseOk("a = 1; b = 2; a = 3;");
  ASSERT_EQ(file->scope.assignments.size(), 3u);
  EXPECT_EQ(file->scope.assignments[2].name, "a");
  EXPECT_EQ(file->scope.assignments[2].expr->number, 3);
}

TEST(Statements, FunctionDefinition) {
  auto file = parseOk("function f(x, y = 2,) =\n  x + y;");
  ASSERT_EQ(file->scope.functions.size(), 1u);
  const auto& f = *file->scope.functions[0];
  EXPECT_EQ(f.name, "f");
  ASSERT_EQ(f.params.size(), 2u);
  EXPECT_EQ(f.params[0].name, "x");
  EXPECT_FALSE(f.params[0].expr);
  EXPECT_EQ(f.params[1].expr->number, 2);
  EXPECT_EQ(printExpr(*f.body), "(x + y)");
  expectSpan(f.loc, 1, 1, 2, 9);
}

TEST(Statements, ModuleDefinitionsNest) {
  auto file = parseOk(
      "module outer(a) {\n"
      "  b = a;\n"
      "  module inner() cube(b);\n"
      "  function g() = 1;\n"
      "  inner();\n"
      "}\n"
      "module single() sphere();\n");
  ASSERT_TRUE(file);
  ASSERT_EQ(file->scope.modules.size(), 2u);
  EXPECT_TRUE(file->scope.children.empty());
  const auto& outer = *file->scope.modules[0];
  EXPECT_EQ(outer.name, "outer");
  ASSERT_EQ(outer.params.size(), 1u);
  expectSpan(outer.loc, 1, 1, 6, 2);
  const auto& body = *outer.body;
  ASSERT_EQ(body.assignments.size(), 1u);
  ASSERT_EQ(body.modules.size(), 1u);
  ASSERT_EQ(body.functions.size(), 1u);
  ASSERT_EQ(body.children.size(), 1u);
  EXPECT_EQ(body.children[0]->name, "inner");
  const auto& inner = *body.modules[0];
  ASSERT_EQ(inner.body->children.size(), 1u);
  EXPECT_EQ(inner.body->children[0]->name, "cube");
  const auto& single = *file->scope.modules[1];
  ASSERT_EQ(single.body->children.size(), 1u);
  EXPECT_EQ(single.body->children[0]->name, "sphere");
}

TEST(Statements, InstantiationChildren) {
  auto file = parseOk(
      "translate([1, 0, 0]) {\n"
      "  cube();\n"
      "  x = 2;\n"
      "  { sphere(); }\n"
      "  ;\n"
      "}\n"
      "rotate(90) scale(2) cylinder(h = 1);\n"
      "color(\"red\");\n");
  ASSERT_TRUE(file);
  const auto& ch = file->scope.children;
  ASSERT_EQ(ch.size(), 3u);
  const auto& t = *ch[0];
  EXPECT_EQ(t.name, "translate");
  expectSpan(t.loc, 1, 1, 1, 21);  // name and arguments, as openscad's location
  ASSERT_EQ(t.args.size(), 1u);
  ASSERT_EQ(t.scope->children.size(), 2u);  // a nested { } adds to the same scope
  EXPECT_EQ(t.scope->children[1]->name, "sphere");
  ASSERT_EQ(t.scope->assignments.size(), 1u);
  EXPECT_EQ(t.scope->assignments[0].name, "x");
  const auto& r = *ch[1];
  ASSERT_EQ(r.scope->children.size(), 1u);
  const auto& s = *r.scope->children[0];
  EXPECT_EQ(s.name, "scale");
  ASSERT_EQ(s.scope->children.size(), 1u);
  EXPECT_EQ(s.scope->children[0]->args[0].name, "h");
  EXPECT_TRUE(ch[2]->scope->children.empty());
  EXPECT_FALSE(ch[2]->elseScope);
}

TEST(Statements, KeywordNamedInstantiations) {
  auto file = parseOk(
      "for (i = [0:2], j = 1) cube(i);\n"
      "let (a = 1) echo(a);\n"
      "assert(true);\n"
      "echo(\"x\");\n"
      "each(1);\n"
      "intersection_for(i = [1, 2]) cube();\n"
      "children(0);\n");
  ASSERT_TRUE(file);
  std::vector<std::string> names;
  for (const auto& c : file->scope.children) names.push_back(c->name);
  EXPECT_EQ(names, (std::vector<std::string>{"for", "let", "assert", "echo", "each",
                                             "intersection_for", "children"}));
  // A for statement keeps all its variables (only list comprehensions nest them).
  EXPECT_EQ(file->scope.children[0]->args.size(), 2u);
  EXPECT_EQ(file->scope.children[1]->scope->children[0]->name, "echo");
}

TEST(Statements, IfElse) {
  auto file = parseOk(
      "if (a) cube();\n"
      "if (b) { sphere(); x = 1; } else if (c) cylinder(); else { }\n"
      "if (d) if (e) cube(); else sphere();\n");
  ASSERT_TRUE(file);
  const auto& ch = file->scope.children;
  ASSERT_EQ(ch.size(), 3u);
  EXPECT_EQ(ch[0]->name, "if");
  ASSERT_EQ(ch[0]->args.size(), 1u);
  EXPECT_EQ(ch[0]->args[0].name, "");
  EXPECT_EQ(ch[0]->args[0].expr->text, "a");
  EXPECT_FALSE(ch[0]->elseScope);
  expectSpan(ch[0]->loc, 1, 1, 1, 7);
  const auto& second = *ch[1];
  ASSERT_TRUE(second.elseScope);
  EXPECT_EQ(second.scope->children.size(), 1u);
  EXPECT_EQ(second.scope->assignments.size(), 1u);
  ASSERT_EQ(second.elseScope->children.size(), 1u);
  const auto& elif = *second.elseScope->children[0];
  EXPECT_EQ(elif.name, "if");
  ASSERT_TRUE(elif.elseScope);
  EXPECT_TRUE(elif.elseScope->children.empty());
  // A dangling else belongs to the nearest if.
  const auto& third = *ch[2];
  EXPECT_FALSE(third.elseScope);
  ASSERT_EQ(third.scope->children.size(), 1u);
  EXPECT_TRUE(third.scope->children[0]->elseScope);
}

TEST(Statements, Modifiers) {
  auto file = parseOk(
      "!cube();\n#sphere();\n%cylinder();\n*cube();\n!#%translate() *cube();\n"
      "* if (a) cube();\n# if (b) cube();\n");
  ASSERT_TRUE(file);
  const auto& ch = file->scope.children;
  ASSERT_EQ(ch.size(), 5u);  // the * ones are gone
  EXPECT_TRUE(ch[0]->isRoot);
  EXPECT_FALSE(ch[0]->isHighlight);
  EXPECT_TRUE(ch[1]->isHighlight);
  EXPECT_TRUE(ch[2]->isBackground);
  const auto& t = *ch[3];
  EXPECT_TRUE(t.isRoot && t.isHighlight && t.isBackground);
  EXPECT_TRUE(t.scope->children.empty());
  EXPECT_EQ(ch[4]->name, "if");
  EXPECT_TRUE(ch[4]->isHighlight);
}

TEST(Statements, BareBlocksJoinTheEnclosingScope) {
  // openscad adds a bare block's contents to the scope around it (no new scope).
  auto file = parseOk("a = 1;\n{ a = 2; b = 3; cube(); { module m() {} } }\n{}\n;;\n");
  ASSERT_TRUE(file);
  EXPECT_EQ(file->scope.assignments.size(), 3u);
  EXPECT_EQ(file->scope.children.size(), 1u);
  EXPECT_EQ(file->scope.modules.size(), 1u);
}

TEST(Statements, UseAndEndMarker) {
  TempDir dir;
  dir.write("lib.scad", "module l() {}\n");
  std::string main = dir.write("main.scad", "use <lib.scad>\necho(1);\n");
  ast::ParseResult r = ast::parseMainFile(main, {"a=1", "b=[1,2]"});
  ASSERT_TRUE(r.file);
  EXPECT_TRUE(r.messages.empty());
  ASSERT_EQ(r.file->uses.size(), 1u);
  EXPECT_EQ(r.file->uses[0], dir.path() + "/lib.scad");
  const auto& as = r.file->scope.assignments;
  ASSERT_EQ(as.size(), 2u);
  EXPECT_EQ(as[0].name, "a");
  EXPECT_EQ(as[0].loc.firstLine, 5);  // after the file, "\n\x03\n", as openscad numbers them
  EXPECT_EQ(as[1].loc.firstLine, 6);
  EXPECT_EQ(ast::mainFileText("x", {"a=1"}), std::string("x\n\x03\na=1;\n"));
}

TEST(Statements, EmptyInputs) {
  for (const char* text : {"", "\n\n", ";", "// only a comment", "/* */", "{}", "\x03"}) {
    auto file = parseOk(text);
    ASSERT_TRUE(file) << text;
    EXPECT_TRUE(file->scope.children.empty());
  }
}

}  // namespace
}  // namespace scad::test
