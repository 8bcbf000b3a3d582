// grammar_parse_check FILE.scad [-D a=1 ...]: parses FILE as the main file and prints the
// parser's messages, one a line, as openscad prints them; exit 1 when the parse fails.
// Used by fuzz_compare.py to compare our parser with openscad's on many inputs.
#include <cstring>
#include <iostream>

#include "grammar/grammar.h"

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: grammar_parse_check FILE.scad [-D name=value ...]\n";
    return 2;
  }
  std::vector<std::string> defines;
  for (int i = 2; i + 1 < argc; i += 2) {
    if (std::strcmp(argv[i], "-D") == 0) defines.push_back(argv[i + 1]);
  }
  scad::ast::ParseResult r =
      scad::ast::parseMainFile(argv[1], defines, scad::ast::libraryPathFromEnvironment());
  for (const auto& m : r.messages) std::cout << m.text << "\n";
  return r.file ? 0 : 1;
}
