// include <...> (text substituted by the lexer, locations in the included file) and
// use <...> (recorded as a resolved path), both looked up beside the including file first,
// then in the library path.
#include <gtest/gtest.h>

#include <cstdlib>

#include "test_util.h"

namespace scad::test {
namespace {

TEST(Include, TextIsSubstitutedWithItsOwnLocations) {
  TempDir dir;
  dir.write("parts/a.scad", "x = 1;\n\ny = 2;\ninclude <b.scad>\n");
  dir.write("parts/b.scad", "z = 3;\n");
  std::string main = dir.write("main.scad", "w = 0;\ninclude <parts/a.scad>\nv = 4;\n");
  ast::ParseResult r = ast::parseFile(main);
  ASSERT_TRUE(r.file);
  EXPECT_TRUE(r.messages.empty());
  const auto& as = r.file->scope.assignments;
  ASSERT_EQ(as.size(), 5u);
  std::vector<std::string> names, files;
  std::vector<int> lines;
  for (const auto& a : as) {
    names.push_back(a.name);
    files.push_back(a.loc.fileName());
    lines.push_back(a.loc.firstLine);
  }
  EXPECT_EQ(names, (std::vector<std::string>{"w", "x", "y", "z", "v"}));
  // Names as openscad prints them in warnings: relative to the main file's folder.
  EXPECT_EQ(files, (std::vector<std::string>{"main.scad", "parts/a.scad", "parts/a.scad",
                                             "parts/b.scad", "main.scad"}));
  EXPECT_EQ(lines, (std::vector<int>{1, 1, 3, 1, 3}));
  EXPECT_EQ(r.file->includedFiles,
            (std::vector<std::string>{dir.path() + "/parts/a.scad", dir.path() + "/parts/b.scad"}));
}

TEST(Include, InTheMiddleOfAStatement) {
  TempDir dir;
  dir.write("value.scad", "42");
  std::string main = dir.write("main.scad", "x = include <value.scad>;\n");
  ast::ParseResult r = ast::parseFile(main);
  ASSERT_TRUE(r.file);
  ASSERT_EQ(r.file->scope.assignments.size(), 1u);
  EXPECT_EQ(r.file->scope.assignments[0].expr->number, 42);
}

TEST(Include, MissingFileWarnsAndContinues) {
  TempDir dir;
  std::string main = dir.write("main.scad", "include <nofile.scad>\na = 1;\n");
  ast::ParseResult r = ast::parseFile(main);
  ASSERT_TRUE(r.file);
  ASSERT_EQ(r.messages.size(), 1u);
  EXPECT_EQ(r.messages[0].severity, ast::ParseMessage::Severity::Warning);
  EXPECT_EQ(r.messages[0].text, "WARNING: Can't open include file 'nofile.scad'.");
  EXPECT_EQ(r.file->scope.assignments.size(), 1u);
}

TEST(Include, RecursionIsRefused) {
  // The main file can be included once; an included file that is still open cannot.
  TempDir dir;
  std::string main = dir.write("self.scad", "include <self.scad>\necho(1);\n");
  ast::ParseResult r = ast::parseFile(main);
  ASSERT_TRUE(r.file);
  EXPECT_EQ(r.file->scope.children.size(), 2u);
  ASSERT_EQ(r.messages.size(), 1u);
  EXPECT_EQ(r.messages[0].text, "WARNING: Can't open include file 'self.scad'.");
  dir.write("a.scad", "include <b.scad>\na = 1;\n");
  dir.write("b.scad", "include <a.scad>\nb = 1;\n");
  r = ast::parseFile(dir.write("m.scad", "include <a.scad>\n"));
  ASSERT_TRUE(r.file);
  EXPECT_EQ(r.file->scope.assignments.size(), 2u);
  ASSERT_EQ(r.messages.size(), 1u);
}

TEST(Include, SameFileTwiceIsIncludedTwice) {
  TempDir dir;
  dir.write("x.scad", "x = 1;\n");
  ast::ParseResult r = ast::parseFile(dir.write("m.scad", "include <x.scad>\ninclude <x.scad>\n"));
  ASSERT_TRUE(r.file);
  EXPECT_EQ(r.file->scope.assignments.size(), 2u);
}

TEST(Include, LibraryPathIsSearchedAfterTheIncludingFolder) {
  TempDir dir;
  dir.write("lib1/only1.scad", "a = 1;\n");
  dir.write("lib2/only2.scad", "b = 2;\n");
  dir.write("lib2/both.scad", "from_lib2 = 1;\n");
  dir.write("lib1/both.scad", "from_lib1 = 1;\n");
  dir.write("src/local.scad", "local = 1;\n");
  dir.write("lib1/local.scad", "not_local = 1;\n");
  std::string main = dir.write(
      "src/main.scad",
      "include <only1.scad>\ninclude <only2.scad>\ninclude <both.scad>\ninclude <local.scad>\n");
  std::vector<std::string> libs = {dir.path() + "/lib1", dir.path() + "/lib2"};
  ast::ParseResult r = ast::parseFile(main, libs);
  ASSERT_TRUE(r.file);
  std::vector<std::string> names;
  for (const auto& a : r.file->scope.assignments) names.push_back(a.name);
  EXPECT_EQ(names, (std::vector<std::string>{"a", "b", "from_lib1", "local"}));
  EXPECT_EQ(r.file->scope.assignments[0].loc.fileName(), "../lib1/only1.scad");
}

TEST(Include, UseIsResolvedFromTheFileThatSaysIt) {
  TempDir dir;
  dir.write("lib/inner.scad", "module inner() {}\n");
  dir.write("lib/outer.scad", "use <inner.scad>\n");
  dir.write("lib3/far.scad", "\n");
  std::string main =
      dir.write("main.scad", "include <lib/outer.scad>\nuse <far.scad>\nuse <nofile.scad>\n");
  ast::ParseResult r = ast::parseFile(main, {dir.path() + "/lib3"});
  ASSERT_TRUE(r.file);
  EXPECT_EQ(r.file->uses, (std::vector<std::string>{dir.path() + "/lib/inner.scad",
                                                    dir.path() + "/lib3/far.scad"}));
  ASSERT_EQ(r.messages.size(), 1u);
  EXPECT_EQ(r.messages[0].text, "WARNING: Can't open library 'nofile.scad'.");
}

TEST(Include, ResolveIncludeDirectly) {
  TempDir dir;
  dir.write("a/x.scad", "");
  dir.write("b/y.scad", "");
  EXPECT_EQ(ast::resolveInclude("x.scad", dir.path() + "/a", {}), dir.path() + "/a/x.scad");
  EXPECT_EQ(ast::resolveInclude("y.scad", dir.path() + "/a", {dir.path() + "/b"}),
            dir.path() + "/b/y.scad");
  EXPECT_EQ(ast::resolveInclude("../b/y.scad", dir.path() + "/a", {}), dir.path() + "/b/y.scad");
  EXPECT_EQ(ast::resolveInclude(dir.path() + "/a/x.scad", "/", {}), dir.path() + "/a/x.scad");
  EXPECT_EQ(ast::resolveInclude("nope.scad", dir.path() + "/a", {dir.path() + "/b"}), "");
  EXPECT_EQ(ast::resolveInclude("a", dir.path(), {}), "");  // a folder is not a file
}

TEST(Include, LibraryPathFromEnvironment) {
  const char* old = std::getenv("OPENSCADPATH");
  std::string saved = old ? old : "";
  setenv("OPENSCADPATH", "/one::/two", 1);
  std::vector<std::string> dirs = ast::libraryPathFromEnvironment();
  ASSERT_GE(dirs.size(), 2u);
  EXPECT_EQ(dirs[0], "/one");
  EXPECT_EQ(dirs[1], "/two");
  EXPECT_EQ(dirs.back(), "/usr/share/openscad/libraries");
  if (old) {
    setenv("OPENSCADPATH", saved.c_str(), 1);
  } else {
    unsetenv("OPENSCADPATH");
  }
}

// The same layouts through openscad: its messages and its view of which file won.
TEST(Include, OpenscadAgreesOnResolution) {
  if (!haveOpenscad()) GTEST_SKIP() << "openscad not on PATH";
  TempDir dir;
  dir.write("lib1/both.scad", "echo(\"lib1\");\n");
  dir.write("lib2/both.scad", "echo(\"lib2\");\n");
  dir.write("lib2/only2.scad", "echo(\"only2\");\n");
  dir.write("src/local.scad", "echo(\"local\");\n");
  dir.write("lib1/local.scad", "echo(\"lib1 local\");\n");
  dir.write("src/main.scad",
            "include <both.scad>\ninclude <only2.scad>\ninclude <local.scad>\n"
            "include <nofile.scad>\n");
  std::string env = "OPENSCADPATH='" + dir.path() + "/lib1:" + dir.path() + "/lib2' ";
  TempDir out;
  std::string cmd = "cd '" + dir.path() + "/src' && " + env + "openscad -o '" + out.path() +
                    "/o.echo' main.scad >/dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  std::vector<std::string> lines = splitLines(readFile(out.path() + "/o.echo"));

  ast::ParseResult r =
      ast::parseFile(dir.path() + "/src/main.scad", {dir.path() + "/lib1", dir.path() + "/lib2"});
  ASSERT_TRUE(r.file);
  std::vector<std::string> ours;
  for (const auto& m : r.messages) ours.push_back(m.text);
  for (const auto& c : r.file->scope.children) ours.push_back("ECHO: " + c->args[0].expr->text);
  std::vector<std::string> theirs;
  for (auto line : lines) {
    auto q = line.find('"');
    if (line.rfind("ECHO: ", 0) == 0 && q != std::string::npos) {
      line = "ECHO: " + line.substr(q + 1, line.size() - q - 2);
    }
    theirs.push_back(line);
  }
  // openscad prints the warning while lexing, before evaluation echoes anything.
  EXPECT_EQ(ours, theirs);
}

}  // namespace
}  // namespace scad::test

namespace scad::test {
namespace {

TEST(Include, LibraryFileNamesAreRelativeToTheMainFolder) {
  TempDir dir;
  std::string lib = dir.write("libs/deep/lib.scad", "x = 1;\ninclude <part.scad>\n");
  dir.write("libs/deep/part.scad", "y = 2;\n");
  dir.write("src/main.scad", "");
  for (std::string mainDir : {dir.path() + "/src", dir.path() + "/src/", dir.path() + "/src/."}) {
    ast::ParseResult r = ast::parseLibraryFile(lib, mainDir);
    ASSERT_TRUE(r.file);
    ASSERT_EQ(r.file->scope.assignments.size(), 2u);
    EXPECT_EQ(r.file->scope.assignments[0].loc.fileName(), "../libs/deep/lib.scad") << mainDir;
    EXPECT_EQ(r.file->scope.assignments[1].loc.fileName(), "../libs/deep/part.scad") << mainDir;
  }
  ast::ParseResult own = ast::parseFile(lib);
  ASSERT_TRUE(own.file);
  EXPECT_EQ(own.file->scope.assignments[0].loc.fileName(), "lib.scad");
  EXPECT_FALSE(ast::parseLibraryFile(dir.path() + "/nope.scad", dir.path()).file);
}

// openscad names a used library's file relative to the main file's folder.
TEST(Include, OpenscadNamesLibraryFilesFromTheMainFolder) {
  if (!haveOpenscad()) GTEST_SKIP() << "openscad not on PATH";
  TempDir dir;
  std::string lib = dir.write("libs/deep/lib.scad", "module m() echo(unknown_here);\n");
  dir.write("src/main.scad", "use <../libs/deep/lib.scad>\nm();\n");
  std::string echo = runOpenscad(dir.path() + "/src", "main.scad");
  ast::ParseResult r = ast::parseLibraryFile(lib, dir.path() + "/src");
  ASSERT_TRUE(r.file);
  const auto& body = *r.file->scope.modules.at(0)->body;
  const auto& id = body.children.at(0)->args.at(0).expr;
  std::string want = "WARNING: Ignoring unknown variable 'unknown_here' in file " +
                     id->loc.fileName() + ", line " + std::to_string(id->loc.firstLine);
  EXPECT_NE(echo.find(want), std::string::npos) << echo;
}

}  // namespace
}  // namespace scad::test
