// Parser messages, file by file: data/errors/NAME.scad parsed as the main file (from its own
// folder, with -D text from NAME.defines) must give exactly the message lines of openscad's
// NAME.expected.echo (its parser errors, include/use warnings and "Can't parse file").
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "test_util.h"

namespace fs = std::filesystem;

namespace scad::test {
namespace {

std::vector<std::string> corpus() {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dataDir() + "/errors", ec)) {
    if (entry.path().extension() == ".scad") names.push_back(entry.path().stem().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

std::string errorsDir() { return dataDir() + "/errors"; }

std::vector<std::string> defines(const std::string& name) {
  std::string path = errorsDir() + "/" + name + ".defines";
  if (!fs::exists(path)) return {};
  return splitLines(readFile(path));
}

bool isParserMessage(const std::string& line) {
  for (const char* prefix : {"ERROR: Parser error", "WARNING: Can't open", "Can't parse file",
                             "Can't open input file"}) {
    if (line.rfind(prefix, 0) == 0) return true;
  }
  return false;
}

std::vector<std::string> messageLines(const std::string& echoText) {
  std::vector<std::string> out;
  for (const auto& line : splitLines(echoText)) {
    if (isParserMessage(line)) out.push_back(line);
  }
  return out;
}

class ErrorCorpus : public ::testing::TestWithParam<std::string> {};

TEST_P(ErrorCorpus, MessagesMatchOpenscad) {
  const std::string name = GetParam();
  std::vector<std::string> expected =
      messageLines(readFile(errorsDir() + "/" + name + ".expected.echo"));
  bool expectFailure = std::any_of(expected.begin(), expected.end(), [](const std::string& l) {
    return l.rfind("Can't parse file", 0) == 0;
  });
  ast::ParseResult r;
  inDir(errorsDir(), [&] { r = ast::parseMainFile(name + ".scad", defines(name)); });
  std::vector<std::string> ours;
  for (const auto& m : r.messages) {
    ours.push_back(m.text);
    EXPECT_EQ(m.severity, m.text.rfind("WARNING", 0) == 0 ? ast::ParseMessage::Severity::Warning
                                                          : ast::ParseMessage::Severity::Error);
  }
  EXPECT_EQ(ours, expected);
  EXPECT_EQ(r.file == nullptr, expectFailure);
}

TEST_P(ErrorCorpus, ExpectedFileIsCurrent) {
  if (!haveOpenscad()) GTEST_SKIP() << "openscad not on PATH";
  const std::string name = GetParam();
  std::string args;
  for (const auto& d : defines(name)) args += " -D '" + d + "'";
  EXPECT_EQ(runOpenscad(errorsDir(), name + ".scad", args),
            readFile(errorsDir() + "/" + name + ".expected.echo"));
}

INSTANTIATE_TEST_SUITE_P(Files, ErrorCorpus, ::testing::ValuesIn(corpus()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           return info.param;
                         });

TEST(Errors, CorpusIsThere) { EXPECT_GE(corpus().size(), 40u); }

TEST(Errors, NamesAreRelativeToTheCurrentFolder) {
  // openscad names the file in a parse error relative to the current folder, and in
  // "Can't parse file" as it was given.
  TempDir dir;
  std::string bad = dir.write("sub/bad.scad", "x = ;\n");
  ast::ParseResult r;
  inDir(dir.path(), [&] { r = ast::parseMainFile(bad); });
  ASSERT_EQ(r.messages.size(), 2u);
  EXPECT_EQ(r.messages[0].text, "ERROR: Parser error: syntax error in file sub/bad.scad, line 1");
  EXPECT_EQ(r.messages[1].text, "Can't parse file '" + bad + "'!");
  inDir(dir.path() + "/sub", [&] { r = ast::parseMainFile("./../sub/bad.scad"); });
  ASSERT_EQ(r.messages.size(), 2u);
  EXPECT_EQ(r.messages[0].text, "ERROR: Parser error: syntax error in file bad.scad, line 1");
  EXPECT_EQ(r.messages[1].text, "Can't parse file './../sub/bad.scad'!");
  dir.write("other/x", "");
  inDir(dir.path() + "/other", [&] { r = ast::parseMainFile("../sub/bad.scad"); });
  EXPECT_EQ(r.messages[0].text,
            "ERROR: Parser error: syntax error in file ../sub/bad.scad, line 1");
}

TEST(Errors, MissingMainFile) {
  ast::ParseResult r = ast::parseMainFile("/nonexistent/dir/x.scad");
  EXPECT_FALSE(r.file);
  ASSERT_EQ(r.messages.size(), 1u);
  EXPECT_EQ(r.messages[0].text, "Can't open input file '/nonexistent/dir/x.scad'!");
  r = ast::parseFile("/nonexistent/dir/x.scad");
  EXPECT_FALSE(r.file);
  EXPECT_EQ(r.messages.size(), 1u);
}

TEST(Errors, LibraryFilesGetNoCantParseLine) {
  // For a used library openscad prints only the parser error.
  ast::ParseResult r = ast::parseText("module m() x(;", "/tmp/lib.scad");
  EXPECT_FALSE(r.file);
  ASSERT_EQ(r.messages.size(), 1u);
  EXPECT_NE(r.messages[0].text.find("syntax error"), std::string::npos);
}

}  // namespace
}  // namespace scad::test
