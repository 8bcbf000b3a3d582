#include "test_util.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

namespace fs = std::filesystem;

namespace scad::test {

std::string dataDir() { return GRAMMAR_TEST_DATA; }

TempDir::TempDir() {
  std::random_device rd;
  for (;;) {
    fs::path p = fs::temp_directory_path() / ("scad_grammar_test_" + std::to_string(rd()));
    if (fs::create_directory(p)) {
      path_ = p.string();
      break;
    }
  }
}

TempDir::~TempDir() {
  std::error_code ec;
  fs::remove_all(path_, ec);
}

std::string TempDir::write(const std::string& name, const std::string& text) const {
  fs::path p = fs::path(path_) / name;
  fs::create_directories(p.parent_path());
  std::ofstream out(p, std::ios::binary);
  out << text;
  return p.string();
}

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<std::string> splitLines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) lines.push_back(line);
  return lines;
}

bool haveOpenscad() {
  static const bool have = std::system("command -v openscad >/dev/null 2>&1") == 0;
  return have;
}

std::string runOpenscad(const std::string& dir, const std::string& name,
                        const std::string& extraArgs) {
  TempDir out;
  std::string echo = out.path() + "/out.echo";
  std::string cmd = "cd '" + dir + "' && openscad -o '" + echo + "' '" + name + "' " + extraArgs +
                    " >/dev/null 2>&1";
  int rc = std::system(cmd.c_str());
  (void)rc;  // a parse error exits 1; the .echo file still holds the messages
  return readFile(echo);
}

std::shared_ptr<ast::File> parseOk(const std::string& text) {
  ast::ParseResult r = ast::parseText(text, "test.scad");
  for (const auto& m : r.messages) ADD_FAILURE() << m.text;
  EXPECT_TRUE(r.file) << "parse failed: " << text;
  return r.file;
}

ast::ExprPtr parseExpr(const std::string& expr) {
  auto file = parseOk("echo(" + expr + ");");
  if (!file || file->scope.children.empty() || file->scope.children[0]->args.empty()) {
    ADD_FAILURE() << "no expression in " << expr;
    return nullptr;
  }
  return file->scope.children[0]->args[0].expr;
}

void changeDir(const std::string& dir) {
  if (chdir(dir.c_str()) != 0) throw std::runtime_error("cannot enter " + dir);
}

std::string currentDir() { return fs::current_path().string(); }

}  // namespace scad::test
