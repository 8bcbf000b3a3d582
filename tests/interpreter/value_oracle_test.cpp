// Oracle tests for values, operators, builtin functions and printExpr: each case file
// (value_*.scad, builtin_*.scad in this folder) is a list of `echo(...)` statements of constant
// expressions. A minimal constant evaluator here (literals, operators, indexing, calls of
// builtin functions, function literals) runs them through the scad_values API, and the
// printed lines must equal the `.expected.echo` file beside it, which was produced by
//   openscad -o NAME.expected.echo NAME.scad        (openscad 2021.01, in this folder)
// When openscad is on PATH, a second test regenerates the expected text live and compares,
// so a stale expected file cannot hide a difference.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "builtin_functions.h"
#include "grammar/grammar.h"
#include "log.h"
#include "value.h"

namespace fs = std::filesystem;

namespace {

using scad::Value;

// The constant subset of the language, enough for the case files.
class ConstEvaluator {
 public:
  explicit ConstEvaluator(scad::Log& log) : log_(log) {}

  Value eval(const scad::ast::Expr& e) {
    using K = scad::ast::ExprKind;
    const auto& ops = e.operands;
    switch (e.kind) {
      case K::Undef:
        return Value();
      case K::Bool:
        return Value(e.boolValue);
      case K::Number:
        return Value(e.number);
      case K::String:
        return Value(e.text);
      case K::Vector: {
        scad::ValueList list;
        for (const auto& op : ops) list.push_back(eval(*op));
        return Value(std::move(list));
      }
      case K::Range: {
        scad::RangeValue r;
        r.begin = eval(*ops[0]).toDouble();
        if (ops.size() == 3) {
          r.step = eval(*ops[1]).toDouble();
          r.end = eval(*ops[2]).toDouble();
        } else {
          r.end = eval(*ops[1]).toDouble();
        }
        return Value(r);
      }
      case K::Unary:
        return scad::unaryOp(e.op, eval(*ops[0]), log_, e.loc);
      case K::Binary: {
        if (e.op == scad::ast::Op::And) {
          return Value(eval(*ops[0]).toBool() && eval(*ops[1]).toBool());
        }
        if (e.op == scad::ast::Op::Or) {
          return Value(eval(*ops[0]).toBool() || eval(*ops[1]).toBool());
        }
        Value a = eval(*ops[0]);
        Value b = eval(*ops[1]);
        return scad::binaryOp(e.op, a, b, log_, e.loc);
      }
      case K::Ternary:
        return eval(*ops[0]).toBool() ? eval(*ops[1]) : eval(*ops[2]);
      case K::Index: {
        Value v = eval(*ops[0]);
        Value i = eval(*ops[1]);
        return scad::indexOp(v, i, log_, e.loc);
      }
      case K::Member:
        return scad::memberOp(eval(*ops[0]), e.text);
      case K::FunctionLiteral: {
        scad::FunctionValue f;
        f.literal = std::shared_ptr<const scad::ast::Expr>(std::shared_ptr<void>(), &e);
        return Value(f);
      }
      case K::Call: {
        if (ops.empty() || ops[0]->kind != K::Identifier) break;
        scad::BuiltinFunction fn = scad::findBuiltinFunction(ops[0]->text);
        if (!fn) break;
        scad::Arguments args;
        for (const auto& a : e.args) args.push_back({a.name, eval(*a.expr)});
        return fn(args, log_, e.loc);
      }
      default:
        break;
    }
    ADD_FAILURE() << "case files may only use constant expressions; got " << scad::printExpr(e);
    return Value();
  }

 private:
  scad::Log& log_;
};

std::string readFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Drops trailing empty lines, as openscad's own test driver compares.
std::string normalize(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  return s + "\n";
}

// Our output for a case file, in openscad's .echo form.
std::string runCases(const fs::path& scadPath) {
  std::string out;
  scad::Log log([&](scad::Severity, const std::string& line) { out += line + "\n"; });
  log.setMainDirectory(scadPath.parent_path().string());
  scad::ast::ParseResult parsed = scad::ast::parseFile(scadPath.string());
  if (!parsed.file) {
    ADD_FAILURE() << "cannot parse " << scadPath;
    return out;
  }
  ConstEvaluator evaluator(log);
  for (const auto& inst : parsed.file->scope.children) {
    if (inst->name != "echo") {
      ADD_FAILURE() << "case files hold only echo() statements: " << inst->name;
      continue;
    }
    std::string text;
    bool first = true;
    for (const auto& a : inst->args) {
      if (!first) text += ", ";
      first = false;
      Value v = evaluator.eval(*a.expr);
      if (!a.name.empty()) text += a.name + " = ";
      v.appendEcho(text);
    }
    log.echo(text);
  }
  return out;
}

std::vector<fs::path> caseFiles() {
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(SCAD_VALUE_CASES_DIR)) {
    std::string name = entry.path().filename().string();
    if (entry.path().extension() == ".scad" &&
        (name.rfind("value_", 0) == 0 || name.rfind("builtin_", 0) == 0)) {
      files.push_back(entry.path());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

// Line-by-line comparison so a failure names the first differing case.
void expectSameText(const std::string& expected, const std::string& actual,
                    const std::string& what) {
  std::istringstream e(expected), a(actual);
  std::string le, la;
  int line = 0;
  while (true) {
    bool he = bool(std::getline(e, le)), ha = bool(std::getline(a, la));
    ++line;
    if (!he && !ha) return;
    if (le != la) {
      ADD_FAILURE() << what << ": line " << line << " differs\n  expected: " << le
                    << "\n  actual:   " << la;
      return;
    }
  }
}

TEST(ValueOracle, MatchesExpectedFiles) {
  auto files = caseFiles();
  ASSERT_FALSE(files.empty());
  for (const fs::path& scadPath : files) {
    fs::path expectedPath = scadPath;
    expectedPath.replace_extension(".expected.echo");
    ASSERT_TRUE(fs::exists(expectedPath)) << expectedPath;
    expectSameText(normalize(readFile(expectedPath)), normalize(runCases(scadPath)),
                   scadPath.filename().string());
  }
}

TEST(ValueOracle, MatchesLiveOpenscad) {
  if (std::system("command -v openscad > /dev/null 2>&1") != 0) {
    GTEST_SKIP() << "openscad not on PATH";
  }
  fs::path tmp = fs::temp_directory_path() / ("scad_value_oracle_" + std::to_string(getpid()));
  fs::create_directories(tmp);
  for (const fs::path& scadPath : caseFiles()) {
    // Run on a copy so the file name (and so the location suffix) is the same.
    fs::path copy = tmp / scadPath.filename();
    fs::copy_file(scadPath, copy, fs::copy_options::overwrite_existing);
    fs::path echo = tmp / "out.echo";
    std::string cmd = "cd '" + tmp.string() + "' && openscad -o out.echo '" +
                      copy.filename().string() + "' > /dev/null 2>&1";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
    expectSameText(normalize(readFile(echo)), normalize(runCases(scadPath)),
                   scadPath.filename().string() + " (live)");
  }
  fs::remove_all(tmp);
}

}  // namespace
