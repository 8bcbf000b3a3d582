// `scadform view [IN] [--handles H.txt] [--method nearest|linear|bbw] [--script S.txt]
//                [--screenshot OUT.png] [--size WxH]`
#include <cstdio>
#include <cstring>
#include <iostream>
#include <string>

#include "commands.h"
#include "viewer/viewer.h"

namespace scadform {
namespace {

int viewCommand(int argc, char** argv) {
  viewer::ViewerOptions o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&](const char* what) -> const char* {
      if (i + 1 >= argc) {
        std::cerr << "scadform view: " << a << " needs " << what << '\n';
        return nullptr;
      }
      return argv[++i];
    };
    const char* v = nullptr;
    if (a == "--handles") {
      if (!(v = value("a handles file"))) return 2;
      o.handlesPath = v;
    } else if (a == "--method") {
      if (!(v = value("nearest, linear or bbw"))) return 2;
      o.method = v;
      if (o.method != "nearest" && o.method != "linear" && o.method != "bbw") {
        std::cerr << "scadform view: --method must be nearest, linear or bbw\n";
        return 2;
      }
    } else if (a == "--script") {
      if (!(v = value("a script file"))) return 2;
      o.scriptPath = v;
    } else if (a == "--screenshot") {
      if (!(v = value("a PNG path"))) return 2;
      o.screenshotPath = v;
    } else if (a == "--size") {
      if (!(v = value("WIDTHxHEIGHT"))) return 2;
      if (std::sscanf(v, "%dx%d", &o.width, &o.height) != 2 || o.width < 400 || o.height < 300) {
        std::cerr << "scadform view: --size must be WIDTHxHEIGHT, at least 400x300\n";
        return 2;
      }
    } else if (!a.empty() && a[0] == '-') {
      std::cerr << "scadform view: unknown option " << a << '\n';
      return 2;
    } else if (o.input.empty()) {
      o.input = a;
    } else {
      std::cerr << "scadform view: more than one input file\n";
      return 2;
    }
  }
  return viewer::runViewer(o);
}

Command registration("view", viewCommand);

}  // namespace
}  // namespace scadform
