// The homework's voxel_info.txt: header `xmin ymin zmin dx nx ny nz`, then (nx+1)*(ny+1)
// tokens of nz+1 characters; token i*(ny+1)+j, character k is voxel (i,j,k). Padding (the
// last character, the j = ny tokens, the i = nx block) is never read, so the hand-written
// cube file with fewer padding characters loads too.
#include <iomanip>

#include "deform/deform.h"
#include "io_util.h"

namespace deform {

int VoxelGrid::filledCount() const {
  int n = 0;
  for (char c : filled) n += c != 0;
  return n;
}

bool readVoxelGrid(const std::string& path, VoxelGrid& G, std::string& error) {
  std::string text;
  if (!io::readFile(path, text, error)) return false;
  io::Tokens tk(path, text);
  if (tk.done()) {
    error = path + ": empty voxel file";
    return false;
  }
  double h[4];
  long long n[3];
  const char* names[] = {"xmin", "ymin", "zmin", "dx"};
  for (int c = 0; c < 4; ++c)
    if (!tk.number(h[c], error, names[c])) return false;
  const char* nn[] = {"nx", "ny", "nz"};
  for (int c = 0; c < 3; ++c)
    if (!tk.integer(n[c], error, nn[c])) return false;
  if (!(h[3] > 0)) {
    error = path + ":1: voxel size dx must be positive";
    return false;
  }
  for (int c = 0; c < 3; ++c)
    if (n[c] < 1 || n[c] > 100000) {
      error = path + ":1: bad grid size " + nn[c] + " = " + std::to_string(n[c]);
      return false;
    }
  if (n[0] * n[1] * n[2] > 400000000LL) {
    error = path + ":1: voxel grid too large";
    return false;
  }
  G.origin = Eigen::Vector3d(h[0], h[1], h[2]);
  G.dx = h[3];
  G.nx = int(n[0]);
  G.ny = int(n[1]);
  G.nz = int(n[2]);
  G.filled.assign(size_t(G.nx) * G.ny * G.nz, 0);
  // Tokens up to the last one we need: i = nx-1, j = ny-1.
  const long long rowTokens = n[1] + 1;
  for (long long i = 0; i < n[0]; ++i) {
    for (long long j = 0; j <= n[1]; ++j) {
      if (tk.done()) {
        if (j == n[1] && i == n[0] - 1) break;  // the final padding token may be missing
        error = tk.where() + ": voxel file truncated: expected " +
                std::to_string(n[0] * rowTokens) + " rows of voxels, token " +
                std::to_string(i * rowTokens + j + 1) + " is missing";
        return false;
      }
      const std::string& s = tk.peek();
      for (char c : s)
        if (c != '0' && c != '1') {
          error = tk.where() + ": voxel token '" + s + "' is not made of 0 and 1";
          return false;
        }
      if (j < n[1]) {
        if ((long long)s.size() < n[2]) {
          error = tk.where() + ": voxel token has " + std::to_string(s.size()) +
                  " characters, need at least nz = " + std::to_string(n[2]);
          return false;
        }
        for (long long k = 0; k < n[2]; ++k)
          G.filled[(size_t(i) * G.ny + j) * G.nz + k] = s[k] == '1';
      }
      tk.skip();
    }
  }
  if (G.filledCount() == 0) {
    error = path + ": voxel file has no filled voxels";
    return false;
  }
  return true;
}

bool writeVoxelGrid(const std::string& path, const VoxelGrid& G, std::string& error) {
  io::OutFile f(path);
  if (!f.ok()) return error = f.openError(), false;
  std::ostream& o = f.stream();
  o << std::setprecision(17) << G.origin.x() << ' ' << G.origin.y() << ' ' << G.origin.z() << ' '
    << G.dx << ' ' << G.nx << ' ' << G.ny << ' ' << G.nz << '\n';
  std::string tok(size_t(G.nz) + 1, '0');
  for (int i = 0; i <= G.nx; ++i)
    for (int j = 0; j <= G.ny; ++j) {
      for (int k = 0; k < G.nz; ++k) tok[k] = (i < G.nx && j < G.ny && G.at(i, j, k)) ? '1' : '0';
      o << tok << '\n';
    }
  return f.commit(error);
}

}  // namespace deform
