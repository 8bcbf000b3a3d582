// Line numbers and file names of nodes, checked against openscad: data/locations.scad
// (which includes files from data/loc/, one with CRLF line ends) echoes unknown variables;
// openscad's warnings name each one's file and line, in evaluation order (which is source
// order here). The warnings we would predict from our AST must be the same lines.
#include <gtest/gtest.h>

#include "test_util.h"

namespace scad::test {
namespace {

void collectIdentifiers(const ast::Expr& e, std::vector<const ast::Expr*>& out) {
  if (e.kind == ast::ExprKind::Identifier) out.push_back(&e);
  for (const auto& o : e.operands) collectIdentifiers(*o, out);
}

TEST(Locations, LinesAndFilesMatchOpenscadWarnings) {
  std::string dir = dataDir();
  ast::ParseResult r = ast::parseFile(dir + "/locations.scad");
  ASSERT_TRUE(r.file);
  std::vector<std::string> ours;
  for (const auto& inst : r.file->scope.children) {
    for (const auto& arg : inst->args) {
      std::vector<const ast::Expr*> ids;
      collectIdentifiers(*arg.expr, ids);
      for (const auto* id : ids) {
        ours.push_back("WARNING: Ignoring unknown variable '" + id->text + "' in file " +
                       id->loc.fileName() + ", line " + std::to_string(id->loc.firstLine));
      }
    }
  }
  std::vector<std::string> theirs;
  for (const auto& line : splitLines(readFile(dir + "/locations.expected.echo"))) {
    if (line.rfind("WARNING: Ignoring unknown variable", 0) == 0) theirs.push_back(line);
  }
  ASSERT_GE(theirs.size(), 20u);
  EXPECT_EQ(ours, theirs);
}

TEST(Locations, ExpectedFileIsCurrent) {
  if (!haveOpenscad()) GTEST_SKIP() << "openscad not on PATH";
  std::string dir = dataDir();
  EXPECT_EQ(runOpenscad(dir, "locations.scad"), readFile(dir + "/locations.expected.echo"));
}

TEST(Locations, ErrorLinesCountNewlinesOnly) {
  // Node locations count "\r\n" as two lines (as openscad's), error messages as one.
  ast::ParseResult r = ast::parseText("a = 1;\r\nb = 2;\r\nc = ;\r\n", "crlf.scad");
  ASSERT_EQ(r.messages.size(), 1u);
  EXPECT_EQ(r.messages[0].text.substr(r.messages[0].text.size() - 6), "line 3");
  auto file = parseOk("a = 1;\r\nb = 2;\r\n");
  ASSERT_TRUE(file);
  EXPECT_EQ(file->scope.assignments[1].loc.firstLine, 3);
}

}  // namespace
}  // namespace scad::test
