// The deformation and viewer subcommands live in a second executable, scadform-tools, next to
// this one. Linking them here would load TetGen, CHOLMOD (with LAPACK, BLAS, gfortran), GLFW,
// OpenGL and X11 - 35 shared libraries - on every run, which cost a plain .scad -> .echo run
// about 15 ms of its 22 ms start-up. Each of those subcommands is registered here as a forwarder
// that replaces this process with scadform-tools, passing the arguments unchanged.
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

#include "commands.h"

namespace scadform {
namespace {

/// The folder of the running executable, from /proc/self/exe ("" when it cannot be read).
std::string executableFolder() {
  char buffer[PATH_MAX];
  const ssize_t n = readlink("/proc/self/exe", buffer, sizeof buffer - 1);
  if (n <= 0) return "";
  const std::string path(buffer, static_cast<size_t>(n));
  const size_t slash = path.rfind('/');
  return slash == std::string::npos ? "." : path.substr(0, slash);
}

/// argv[0] is the subcommand name; on success this does not return.
int forwardToTools(int argc, char** argv) {
  const std::string tools = executableFolder() + "/scadform-tools";
  std::vector<char*> args;
  args.push_back(const_cast<char*>(tools.c_str()));
  for (int i = 0; i < argc; ++i) args.push_back(argv[i]);
  args.push_back(nullptr);
  execv(tools.c_str(), args.data());
  std::cerr << "scadform: cannot run '" << tools << "' for the '" << argv[0]
            << "' subcommand: " << std::strerror(errno) << "\n";
  return 2;
}

const Command kForwarded[] = {{"tetra", forwardToTools},
                              {"voxelize", forwardToTools},
                              {"weights", forwardToTools},
                              {"deform", forwardToTools},
                              {"view", forwardToTools}};

}  // namespace
}  // namespace scadform
