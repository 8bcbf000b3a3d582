// Evaluator cases: each tests/interpreter/eval_*_cases.scad runs through scad::run and its
// messages must equal the .expected.echo openscad 2021.01 wrote for it (regenerate with the
// commands in tests/interpreter/CMakeLists.txt). A first line "// args: -D a=1 ..." gives
// command-line defines. eval_tree_cases.scad also has an .expected.csg for dumpCsg.
#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "interpreter/interpreter.h"

namespace {

const std::string kDir = SCAD_EVAL_CASES_DIR;

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Drops trailing lines that hold only whitespace, as OpenSCAD's test driver does.
std::string normalize(std::string s) {
  while (!s.empty()) {
    size_t end = s.size();
    size_t start = s.rfind('\n', end - 2 < end ? end - 2 : 0);
    start = start == std::string::npos ? 0 : start + 1;
    if (s.find_first_not_of(" \t\r\n\f\v", start) != std::string::npos) break;
    s.erase(start);
  }
  return s;
}

struct Ran {
  std::string echo;
  scad::RunResult result;
};

Ran runCase(const std::string& name) {
  scad::RunOptions options;
  options.file = kDir + "/" + name;
  std::istringstream first(readFile(options.file));
  std::string line;
  std::getline(first, line);
  if (line.rfind("// args:", 0) == 0) {
    std::istringstream words(line.substr(8));
    std::string w;
    while (words >> w)
      if (w != "-D") options.defines.push_back(w);
  }
  Ran r;
  r.result = scad::run(options, [&](scad::Severity, const std::string& l) {
    r.echo += l;
    r.echo += '\n';
  });
  return r;
}

class EvalCase : public ::testing::TestWithParam<const char*> {};

TEST_P(EvalCase, MatchesOpenscadEcho) {
  std::string name = GetParam();
  Ran r = runCase(name + ".scad");
  std::string expected = readFile(kDir + "/" + name + ".expected.echo");
  ASSERT_FALSE(expected.empty() && name != "eval_tree_cases") << "missing expected file";
  EXPECT_EQ(normalize(expected), normalize(r.echo));
  EXPECT_EQ(r.result.exitCode, 0);
}

INSTANTIATE_TEST_SUITE_P(Cases, EvalCase,
                         ::testing::Values("eval_scope_cases", "eval_errors_cases",
                                           "eval_recursion_cases", "eval_module_recursion_cases",
                                           "eval_defines_cases", "eval_tree_cases"));

TEST(EvalTree, DumpMatchesOpenscadCsg) {
  Ran r = runCase("eval_tree_cases.scad");
  ASSERT_TRUE(r.result.root);
  EXPECT_EQ(readFile(kDir + "/eval_tree_cases.expected.csg"), scad::dumpCsg(*r.result.root));
}

TEST(EvalTree, NodeShapes) {
  Ran r = runCase("eval_tree_cases.scad");
  ASSERT_TRUE(r.result.root);
  const auto& top = r.result.root->children;
  ASSERT_GE(top.size(), 3u);
  // cube(2): size expanded to a 3-vector, center defaulted.
  EXPECT_EQ(top[0]->name, "cube");
  const scad::Param* size = top[0]->param("size");
  ASSERT_TRUE(size);
  ASSERT_EQ(size->kind, scad::Param::Kind::List);
  ASSERT_EQ(size->list.size(), 3u);
  EXPECT_EQ(size->list[2].number, 2);
  // translate -> a 4x4 multmatrix with the child below it, $fn from the call.
  EXPECT_EQ(top[1]->name, "multmatrix");
  ASSERT_EQ(top[1]->params.size(), 1u);
  EXPECT_EQ(top[1]->params[0].second.list.size(), 4u);
  EXPECT_EQ(top[1]->params[0].second.list[2].list[3].number, 3);
  ASSERT_EQ(top[1]->children.size(), 1u);
  EXPECT_EQ(top[1]->children[0]->param("$fn")->number, 8);
  // user modules are groups; the modifiers are kept.
  EXPECT_EQ(top[3]->name, "color");
  EXPECT_EQ(top[3]->children[0]->name, "group");
  EXPECT_TRUE(top[top.size() - 2]->isBackground);
  EXPECT_TRUE(top.back()->isHighlight);
}

TEST(EvalErrors, StopEvaluationAndEmptyTheTree) {
  Ran r = runCase("eval_errors_cases.scad");
  EXPECT_TRUE(r.result.evaluationError);
  EXPECT_TRUE(r.result.root->children.empty());
  EXPECT_EQ(r.echo.find("never"), std::string::npos);
}

// Writes `text` to a temporary .scad and runs it.
Ran runText(const std::string& text) {
  std::string path = ::testing::TempDir() + "/eval_inline.scad";
  {
    std::ofstream out(path, std::ios::binary);
    out << text;
  }
  scad::RunOptions options;
  options.file = path;
  Ran r;
  r.result = scad::run(options, [&](scad::Severity, const std::string& l) {
    r.echo += l;
    r.echo += '\n';
  });
  return r;
}

TEST(EvalLimits, DeeplyNestedExpressionDoesNotCrash) {
  // 10,000 nested parentheses and a 10,000-term sum: evaluated or refused, never a crash.
  std::string open(10000, '('), close(10000, ')');
  Ran a = runText("echo(" + open + "1" + close + ");\n");
  EXPECT_TRUE(a.echo.find("ECHO: 1") != std::string::npos || a.result.exitCode == 1) << a.echo;
  std::string sum = "x = 0";
  for (int i = 0; i < 10000; ++i) sum += " + 1";
  Ran b = runText(sum + ";\necho(x);\n");
  EXPECT_TRUE(b.echo.find("ECHO: 10000") != std::string::npos || b.result.exitCode == 1)
      << b.echo.substr(0, 200);
}

TEST(EvalLimits, MutualRecursionIsDetected) {
  Ran r =
      runText("function f(n) = g(n) + 1;\nfunction g(n) = f(n) + 1;\necho(f(0));\necho(\"no\");\n");
  EXPECT_EQ(r.echo.rfind("ERROR: Recursion detected calling function", 0), 0u) << r.echo;
  EXPECT_EQ(r.echo.find("ECHO"), std::string::npos);
}

TEST(EvalLimits, ClosureRecursionIsDetected) {
  Ran r = runText("f = function(n) f(n + 1) + 1;\necho(f(0));\n");
  EXPECT_NE(r.echo.find("ERROR: Recursion detected"), std::string::npos) << r.echo;
}

TEST(EvalPerformance, TailCallsAreLoops) {
  // eval_recursion_cases.scad makes a million tail calls (its output is checked above); they
  // run as a loop: constant native stack and well under a few seconds even on a loaded machine.
  auto start = std::chrono::steady_clock::now();
  Ran r = runCase("eval_recursion_cases.scad");
  double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_NE(r.echo.find("ECHO: 5.00001e+11"), std::string::npos);
  EXPECT_LT(seconds, 5.0);
}

}  // namespace
