// Triangle surfaces: STL (ASCII and binary), OFF, OBJ. Readers refuse broken files (truncated,
// non-finite coordinates, no triangles, bad indices) with "file:line: what".
#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <iomanip>

#include "deform/deform.h"
#include "io_util.h"

namespace deform {
namespace {

bool finishSurface(const std::string& path, const std::vector<double>& v, const std::vector<int>& f,
                   TriSurface& S, std::string& error) {
  if (f.empty()) {
    error = path + ": no triangles";
    return false;
  }
  const int n = int(v.size() / 3);
  S.V.resize(n, 3);
  for (size_t i = 0; i < v.size(); ++i) S.V(i / 3, i % 3) = v[i];
  S.F.resize(f.size() / 3, 3);
  for (size_t i = 0; i < f.size(); ++i) {
    if (f[i] < 0 || f[i] >= n) {
      error = path + ": triangle " + std::to_string(i / 3) + " refers to vertex " +
              std::to_string(f[i]) + ", but there are " + std::to_string(n);
      return false;
    }
    S.F(i / 3, i % 3) = f[i];
  }
  return true;
}

bool readBinaryStl(const std::string& path, const std::string& data, TriSurface& S,
                   std::string& error) {
  uint32_t n;
  std::memcpy(&n, data.data() + 80, 4);
  if (data.size() < 84 + 50ull * n) {
    error = path + ": binary STL truncated: header says " + std::to_string(n) +
            " triangles, the file holds " + std::to_string((data.size() - 84) / 50);
    return false;
  }
  std::vector<double> v;
  std::vector<int> f;
  v.reserve(9ull * n);
  for (uint32_t t = 0; t < n; ++t) {
    const char* p = data.data() + 84 + 50ull * t + 12;
    for (int c = 0; c < 9; ++c) {
      float x;
      std::memcpy(&x, p + 4 * c, 4);
      if (!std::isfinite(x)) {
        error = path + ": triangle " + std::to_string(t) + " has a non-finite coordinate";
        return false;
      }
      v.push_back(x);
    }
    for (int c = 0; c < 3; ++c) f.push_back(int(3 * t + c));
  }
  return finishSurface(path, v, f, S, error);
}

bool readAsciiStl(const std::string& path, const std::string& text, TriSurface& S,
                  std::string& error) {
  io::Tokens tk(path, text);
  std::string w;
  tk.word(w, error, "solid");
  // The solid's name runs to the end of the line; skip to the first "facet" or "endsolid".
  while (!tk.done() && tk.peek() != "facet" && tk.peek() != "endsolid") tk.skip();
  std::vector<double> v;
  std::vector<int> f;
  auto expect = [&](const char* kw) {
    if (!tk.word(w, error, kw)) return false;
    if (w != kw) {
      error = tk.where() + ": expected '" + kw + "', got '" + w + "'";
      return false;
    }
    return true;
  };
  bool ended = false;
  while (!tk.done()) {
    if (tk.peek() == "endsolid") {
      ended = true;
      break;
    }
    double d;
    if (!expect("facet") || !expect("normal")) return false;
    for (int c = 0; c < 3; ++c) {
      // Normals are recomputed; only require them to parse (some writers emit "nan").
      if (!tk.word(w, error, "normal component")) return false;
    }
    if (!expect("outer") || !expect("loop")) return false;
    for (int k = 0; k < 3; ++k) {
      if (!expect("vertex")) return false;
      for (int c = 0; c < 3; ++c) {
        if (!tk.number(d, error, "vertex coordinate")) return false;
        v.push_back(d);
      }
      f.push_back(int(v.size() / 3 - 1));
    }
    if (!expect("endloop") || !expect("endfacet")) return false;
  }
  if (!ended) {
    error = tk.where() + ": ASCII STL truncated (no 'endsolid')";
    return false;
  }
  return finishSurface(path, v, f, S, error);
}

bool readStl(const std::string& path, TriSurface& S, std::string& error) {
  std::string data;
  if (!io::readFile(path, data, error)) return false;
  if (data.empty()) {
    error = path + ": empty file";
    return false;
  }
  // Binary when the size matches the triangle count in the header; ASCII when it starts with
  // "solid" and is not such a binary file (binary files may also start with "solid").
  bool binarySize = false;
  if (data.size() >= 84) {
    uint32_t n;
    std::memcpy(&n, data.data() + 80, 4);
    binarySize = data.size() == 84 + 50ull * n;
  }
  size_t s = data.find_first_not_of(" \t\r\n");
  bool asciiStart = s != std::string::npos && data.compare(s, 5, "solid") == 0;
  if (asciiStart && !binarySize) {
    if (data.find('\0') != std::string::npos) {
      if (data.size() >= 84) return readBinaryStl(path, data, S, error);
      error = path + ": broken STL (binary data in an ASCII file)";
      return false;
    }
    return readAsciiStl(path, data, S, error);
  }
  if (data.size() < 84) {
    error = path + ": binary STL truncated (" + std::to_string(data.size()) +
            " bytes, the header alone is 84)";
    return false;
  }
  return readBinaryStl(path, data, S, error);
}

// Fan-triangulate a polygon given as vertex indices.
void fan(const std::vector<int>& poly, std::vector<int>& f) {
  for (size_t i = 1; i + 1 < poly.size(); ++i) {
    f.push_back(poly[0]);
    f.push_back(poly[i]);
    f.push_back(poly[i + 1]);
  }
}

bool readOff(const std::string& path, TriSurface& S, std::string& error) {
  std::string text;
  if (!io::readFile(path, text, error)) return false;
  io::Tokens tk(path, text, '#');
  std::string w;
  if (!tk.word(w, error, "OFF") || w != "OFF") {
    error = path + ":1: not an OFF file (expected 'OFF')";
    return false;
  }
  long long nv, nf, ne;
  if (!tk.integer(nv, error, "vertex count") || !tk.integer(nf, error, "face count") ||
      !tk.integer(ne, error, "edge count"))
    return false;
  if (nv < 0 || nf < 0 || tk.remaining() < size_t(3 * nv)) {
    error = tk.where() + ": OFF counts do not match the file (truncated?)";
    return false;
  }
  std::vector<double> v(3 * nv);
  for (auto& x : v)
    if (!tk.number(x, error, "vertex coordinate")) return false;
  std::vector<int> f, poly;
  for (long long i = 0; i < nf; ++i) {
    long long k;
    if (!tk.integer(k, error, "face size")) return false;
    if (k < 3 || k > 100000) {
      error = tk.where() + ": bad face size " + std::to_string(k);
      return false;
    }
    poly.resize(k);
    int line = tk.line();
    for (long long c = 0; c < k; ++c) {
      long long idx;
      if (!tk.integer(idx, error, "vertex index")) return false;
      if (idx < 0 || idx >= nv) {
        error = path + ":" + std::to_string(line) + ": vertex index " + std::to_string(idx) +
                " out of range";
        return false;
      }
      poly[c] = int(idx);
    }
    // Optional colour on the rest of the line is skipped by the next integer read failing;
    // be tolerant: skip tokens on the same line.
    while (!tk.done() && tk.line() == line) tk.skip();
    fan(poly, f);
  }
  return finishSurface(path, v, f, S, error);
}

bool readObj(const std::string& path, TriSurface& S, std::string& error) {
  std::string text;
  if (!io::readFile(path, text, error)) return false;
  std::istringstream lines(text);
  std::string line;
  int lineNo = 0;
  std::vector<double> v;
  std::vector<int> f, poly;
  while (std::getline(lines, line)) {
    ++lineNo;
    io::Tokens tk(path, line, '#');
    if (tk.done()) continue;
    std::string kw = tk.peek();
    tk.skip();
    const std::string where = path + ":" + std::to_string(lineNo);
    if (kw == "v") {
      for (int c = 0; c < 3; ++c) {
        double d;
        if (tk.done() || !io::parseDouble(tk.peek(), d)) {
          error = where + ": bad vertex (need three finite coordinates)";
          return false;
        }
        v.push_back(d);
        tk.skip();
      }
    } else if (kw == "f") {
      poly.clear();
      while (!tk.done()) {
        std::string t = tk.peek().substr(0, tk.peek().find('/'));
        long long idx;
        if (!io::parseInt(t, idx) || idx == 0) {
          error = where + ": bad face index '" + tk.peek() + "'";
          return false;
        }
        long long n = (long long)v.size() / 3;
        long long z = idx > 0 ? idx - 1 : n + idx;
        if (z < 0 || z >= n) {
          error = where + ": face index " + std::to_string(idx) + " out of range";
          return false;
        }
        poly.push_back(int(z));
        tk.skip();
      }
      if (poly.size() < 3) {
        error = where + ": face with fewer than three vertices";
        return false;
      }
      fan(poly, f);
    }
    // vn, vt, o, g, s, usemtl, mtllib: ignored
  }
  return finishSurface(path, v, f, S, error);
}

}  // namespace

bool readSurface(const std::string& path, TriSurface& S, std::string& error) {
  const std::string ext = io::extension(path);
  if (ext == ".stl") return readStl(path, S, error);
  if (ext == ".off") return readOff(path, S, error);
  if (ext == ".obj") return readObj(path, S, error);
  error = path + ": unknown surface format '" + ext + "' (expected .stl, .off or .obj)";
  return false;
}

bool writeSurface(const std::string& path, const TriSurface& S, std::string& error) {
  const std::string ext = io::extension(path);
  if (ext != ".stl" && ext != ".off" && ext != ".obj") {
    error = path + ": unknown surface format '" + ext + "' (expected .stl, .off or .obj)";
    return false;
  }
  io::OutFile file(path);
  if (!file.ok()) return error = file.openError(), false;
  std::ostream& o = file.stream();
  o << std::setprecision(17);
  if (ext == ".stl") {
    o << "solid scadform\n";
    for (int f = 0; f < S.F.rows(); ++f) {
      Eigen::Vector3d a = S.V.row(S.F(f, 0)), b = S.V.row(S.F(f, 1)), c = S.V.row(S.F(f, 2));
      Eigen::Vector3d n = (b - a).cross(c - a);
      if (n.norm() > 0) n.normalize();
      o << "  facet normal " << n.x() << ' ' << n.y() << ' ' << n.z() << "\n    outer loop\n";
      for (const Eigen::Vector3d* p : {&a, &b, &c})
        o << "      vertex " << p->x() << ' ' << p->y() << ' ' << p->z() << '\n';
      o << "    endloop\n  endfacet\n";
    }
    o << "endsolid scadform\n";
  } else if (ext == ".off") {
    o << "OFF\n" << S.V.rows() << ' ' << S.F.rows() << " 0\n";
    for (int i = 0; i < S.V.rows(); ++i)
      o << S.V(i, 0) << ' ' << S.V(i, 1) << ' ' << S.V(i, 2) << '\n';
    for (int f = 0; f < S.F.rows(); ++f)
      o << "3 " << S.F(f, 0) << ' ' << S.F(f, 1) << ' ' << S.F(f, 2) << '\n';
  } else {
    for (int i = 0; i < S.V.rows(); ++i)
      o << "v " << S.V(i, 0) << ' ' << S.V(i, 1) << ' ' << S.V(i, 2) << '\n';
    for (int f = 0; f < S.F.rows(); ++f)
      o << "f " << S.F(f, 0) + 1 << ' ' << S.F(f, 1) + 1 << ' ' << S.F(f, 2) + 1 << '\n';
  }
  return file.commit(error);
}

}  // namespace deform
