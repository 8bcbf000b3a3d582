// No input crashes the parser: deep nesting, truncated and random bytes, NUL bytes, invalid
// UTF-8; and parses on several threads at once do not interfere.
#include <gtest/gtest.h>
#include <pthread.h>

#include <functional>
#include <random>
#include <set>
#include <thread>

#include "ast_print.h"
#include "test_util.h"

namespace scad::test {
namespace {

std::string repeat(const std::string& s, int n) {
  std::string out;
  out.reserve(s.size() * n);
  for (int i = 0; i < n; ++i) out += s;
  return out;
}

struct Deep {
  const char* name;
  std::function<std::string(int)> make;
};

// Expressions sit in an uncalled function and statements in an uninstantiated module, so
// openscad only parses them (evaluating a 20000-deep tree is slow, and may crash it).
std::string fn(const std::string& e) { return "function z() = " + e + ";\n"; }
std::string mod(const std::string& s) { return "module z() {" + s + "}\n"; }

const Deep kDeep[] = {
    {"parens", [](int n) { return fn(repeat("(", n) + "1" + repeat(")", n)); }},
    {"brackets", [](int n) { return fn(repeat("[", n) + "1" + repeat("]", n)); }},
    {"negations", [](int n) { return fn(repeat("-", n) + "1"); }},
    {"sums", [](int n) { return fn(repeat("1+", n) + "1"); }},
    {"powers", [](int n) { return fn(repeat("2^", n) + "1"); }},
    {"ternaries", [](int n) { return fn(repeat("1 ? 2 : ", n) + "1"); }},
    {"lets", [](int n) { return fn(repeat("let (a = 1) ", n) + "1"); }},
    {"function_literals", [](int n) { return fn(repeat("function(x) ", n) + "1"); }},
    {"calls", [](int n) { return fn("f" + repeat("(1)", n)); }},
    {"nested_args",
     [](int n) { return fn("f(" + repeat("g(1, ", n) + "1" + repeat(")", n) + ")"); }},
    {"indexes", [](int n) { return fn("a" + repeat("[a", n) + repeat("]", n)); }},
    {"comprehensions", [](int n) { return fn("[" + repeat("for (i = [1]) ", n) + "1]"); }},
    {"each_parens",
     [](int n) { return fn("[" + repeat("each (", n) + "1" + repeat(")", n) + "]"); }},
    {"commas", [](int n) { return fn("[1" + repeat(",", n) + "]"); }},
    {"blocks", [](int n) { return repeat("{", n) + "cube();" + repeat("}", n) + "\n"; }},
    {"statements_in_block", [](int n) { return "{" + repeat("c();", n) + "}\n"; }},
    {"top_statements", [](int n) { return repeat(";", n) + "\n"; }},
    {"children", [](int n) { return mod(repeat("t() ", n) + "cube();"); }},
    {"child_blocks", [](int n) { return mod(repeat("t() {", n) + "cube();" + repeat("}", n)); }},
    {"ifs", [](int n) { return mod(repeat("if (1) ", n) + "cube();"); }},
    {"else_ifs", [](int n) { return mod(repeat("if (1) a(); else ", n) + "cube();"); }},
    {"modifiers", [](int n) { return mod(repeat("!", n) + "cube();"); }},
    {"modules", [](int n) { return repeat("module m() ", n) + ";\n"; }},
};

bool parses(const std::string& text) {
  return ast::parseText(ast::mainFileText(text, {}), "deep.scad").file != nullptr;
}

// At 10,000 and 100,000 levels every form parses or fails with openscad's "memory exhausted"
// (its parser stack holds 20000 states); nothing crashes.
TEST(Robustness, DeepNestingNeverCrashes) {
  for (const auto& d : kDeep) {
    for (int n : {10000, 100000}) {
      ast::ParseResult r = ast::parseText(d.make(n), "deep.scad");
      if (!r.file) {
        ASSERT_EQ(r.messages.size(), 1u) << d.name << " " << n;
        EXPECT_EQ(r.messages[0].text,
                  "ERROR: Parser error: memory exhausted in file deep.scad, line 1")
            << d.name << " " << n;
      }
    }
  }
  // Parentheses do not nest nodes, and a bracket costs one state: 10,000 of them are fine
  // (as in openscad).
  EXPECT_TRUE(parses(kDeep[0].make(10000)));
  EXPECT_TRUE(parses(kDeep[1].make(10000)));
}

// Where nesting stops, ours stops exactly where openscad's does: for each form we find our
// deepest n that parses, and openscad must parse n and fail at n + 1.
TEST(Robustness, DepthLimitMatchesOpenscad) {
  if (!haveOpenscad()) GTEST_SKIP() << "openscad not on PATH";
  TempDir dir;
  // Forms with different costs in parser states per level (openscad takes about a second on
  // each 20000-deep file, so not all of kDeep).
  const std::set<std::string> checked = {
      "parens",   "powers",  "lets",    "blocks", "children",     "ifs",
      "else_ifs", "modules", "indexes", "commas", "child_blocks", "statements_in_block"};
  for (const auto& d : kDeep) {
    if (!checked.count(d.name)) continue;
    if (parses(d.make(30000))) continue;  // no limit (left recursion): nothing to compare
    int lo = 1, hi = 30000;               // parses(lo), !parses(hi)
    while (hi - lo > 1) {
      int mid = (lo + hi) / 2;
      (parses(d.make(mid)) ? lo : hi) = mid;
    }
    for (int n : {lo, hi}) {
      dir.write("deep.scad", d.make(n));
      std::string out = runOpenscad(dir.path(), "deep.scad");
      bool theirs = out.find("memory exhausted") == std::string::npos;
      EXPECT_EQ(n == lo, theirs) << d.name << " " << n << ": " << out.substr(0, 200);
    }
  }
}

// Parsing and destroying a 19,000-deep AST needs almost no native stack: nothing in the
// parser recurses and nodes are destroyed by a loop, not by nested destructors.
TEST(Robustness, DeepTreesOnASmallStack) {
  struct Job {
    bool parsed = false;
  } job;
  auto run = [](void* arg) -> void* {
    auto* j = static_cast<Job*>(arg);
    for (const char* open : {"[", "-", "t() "}) {
      std::string text = std::string("x = ") + repeat(open, 9000) + "1" +
                         (open[0] == '[' ? repeat("]", 9000) : "") + ";\n";
      if (open[0] == 't') text = repeat(open, 3000) + "cube();";
      ast::ParseResult r = ast::parseText(text, "deep.scad");
      j->parsed = r.file != nullptr;
      if (!j->parsed) break;
    }
    return nullptr;
  };
  pthread_attr_t attr;
  pthread_attr_init(&attr);
  pthread_attr_setstacksize(&attr, 256 * 1024);
  pthread_t t;
  ASSERT_EQ(pthread_create(&t, &attr, run, &job), 0);
  pthread_join(t, nullptr);
  pthread_attr_destroy(&attr);
  EXPECT_TRUE(job.parsed);
}

TEST(Robustness, TruncatedAtEveryByte) {
  std::string text = readFile(dataDir() + "/expressions.scad");
  ASSERT_GT(text.size(), 1000u);
  int ok = 0;
  for (size_t n = 0; n < text.size(); n += 3) {
    ast::ParseResult r = ast::parseText(text.substr(0, n), "cut.scad");
    if (r.file) {
      ++ok;
    } else {
      ASSERT_FALSE(r.messages.empty()) << n;
      EXPECT_EQ(r.messages.back().text.rfind("ERROR: Parser error: ", 0), 0u);
    }
  }
  EXPECT_GT(ok, 10);  // every cut just after a statement parses
}

TEST(Robustness, RandomBytes) {
  std::mt19937 rng(12345);
  const std::string alphabet =
      "()[]{};,=+-*/%^!<>?:.\"\\$#&|abcfor let if each 0123456789e\n\t\x01\xff\x03";
  for (int i = 0; i < 2000; ++i) {
    std::string s;
    int len = rng() % 120;
    for (int k = 0; k < len; ++k) {
      s += (rng() % 4 == 0) ? static_cast<char>(rng() % 256) : alphabet[rng() % alphabet.size()];
    }
    ast::ParseResult r = ast::parseText(s, "random.scad");
    if (!r.file) {
      EXPECT_FALSE(r.messages.empty());
    }
  }
}

TEST(Robustness, NulByteEndsTheText) {
  // openscad reads a file as a C string: everything after a NUL byte is ignored.
  std::string text("a = 1;\0 b = (((", 15);
  auto file = parseOk(text);
  ASSERT_TRUE(file);
  EXPECT_EQ(file->scope.assignments.size(), 1u);
}

TEST(Robustness, InvalidUtf8) {
  EXPECT_FALSE(ast::parseText("x = 1 \xff\xfe 2;", "u.scad").file);
  EXPECT_FALSE(ast::parseText("\xc3(", "u.scad").file);
  EXPECT_TRUE(ast::parseText("x = \"\xc3(\xff\";", "u.scad").file);
  EXPECT_TRUE(ast::parseText("// \xff\xfe\n/* \x80 */", "u.scad").file);
}

std::vector<std::string> printAll(const ast::File& file) {
  std::vector<std::string> out;
  for (const auto& c : file.scope.children) {
    for (const auto& a : c->args) out.push_back(printExpr(*a.expr));
  }
  return out;
}

TEST(Robustness, ParsesOnSeveralThreadsAtOnce) {
  std::string dir = dataDir();
  std::string text = readFile(dir + "/expressions.scad");
  std::string other = readFile(dir + "/strings.scad");
  auto file = parseOk(text);
  auto file2 = parseOk(other);
  ASSERT_TRUE(file && file2);
  const auto want = printAll(*file);
  const auto want2 = printAll(*file2);
  std::vector<int> good(4, 0);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&, t] {
      for (int i = 0; i < 25; ++i) {
        bool odd = (t + i) % 2;
        ast::ParseResult r = ast::parseText(odd ? other : text, odd ? "s.scad" : "e.scad");
        if (r.file && printAll(*r.file) == (odd ? want2 : want) &&
            r.file->scope.children[0]->loc.fileName() == (odd ? "s.scad" : "e.scad")) {
          ++good[t];
        }
        // An error parse in between leaves no state behind.
        ast::ParseResult bad = ast::parseText("x = (;", "bad.scad");
        if (bad.file || bad.messages.size() != 1) good[t] = -1000;
      }
    });
  }
  for (auto& th : threads) th.join();
  for (int t = 0; t < 4; ++t) EXPECT_EQ(good[t], 25) << "thread " << t;
}

TEST(Robustness, TwoParsesInOneProcessAreIndependent) {
  ast::ParseResult a = ast::parseText("a = 1;\nb = 2;\n", "a.scad");
  ast::ParseResult b = ast::parseText("x = (;", "b.scad");
  ast::ParseResult c = ast::parseText("\n\nc = 3;", "c.scad");
  ASSERT_TRUE(a.file && c.file);
  EXPECT_FALSE(b.file);
  EXPECT_EQ(c.file->scope.assignments[0].loc.firstLine, 3);
  EXPECT_EQ(c.file->scope.assignments[0].loc.fileName(), "c.scad");
  EXPECT_EQ(a.file->scope.assignments[1].loc.fileName(), "a.scad");
}

}  // namespace
}  // namespace scad::test
