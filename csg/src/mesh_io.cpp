// STL (ASCII in openscad 2021.01's exact layout, binary), OFF and OBJ: writing through a
// temporary file and a rename, and reading with clear messages for broken files.
#include "mesh_io.h"

#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include "csg/csg.h"
#include "tessellate.h"

namespace csg {

bool meshFormatFromName(const std::string& name, MeshFormat* format) {
  if (name == "asciistl" || name == "stl")
    *format = MeshFormat::AsciiStl;
  else if (name == "binstl")
    *format = MeshFormat::BinaryStl;
  else if (name == "off")
    *format = MeshFormat::Off;
  else if (name == "obj")
    *format = MeshFormat::Obj;
  else
    return false;
  return true;
}

namespace {

// openscad streams doubles with the default ostream settings: 6 significant digits, %g style.
std::string num(double d) {
  std::ostringstream s;
  s << d;
  return s.str();
}

std::string vertexText(const Vec3& p) { return num(p[0]) + " " + num(p[1]) + " " + num(p[2]); }

Vec3 unitNormal(const Vec3& a, const Vec3& b, const Vec3& c, bool* ok) {
  Vec3 u{b[0] - a[0], b[1] - a[1], b[2] - a[2]}, v{c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  Vec3 n{u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
  double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  for (double& x : n) x /= len;
  *ok = std::isfinite(n[0]) && std::isfinite(n[1]) && std::isfinite(n[2]);
  return n;
}

std::string asciiStl(const Mesh& m) {
  std::string out = "solid OpenSCAD_Model\n";
  for (const auto& t : m.triangles) {
    const Vec3 &a = m.vertices[t[0]], &b = m.vertices[t[1]], &c = m.vertices[t[2]];
    std::string sa = vertexText(a), sb = vertexText(b), sc = vertexText(c);
    // openscad drops facets whose vertices print identically.
    if (sa == sb || sa == sc || sb == sc) continue;
    bool ok;
    Vec3 n = unitNormal(a, b, c, &ok);
    out += "  facet normal ";
    out += ok ? vertexText(n) : std::string("0 0 0");
    out += "\n    outer loop\n      vertex " + sa + "\n      vertex " + sb + "\n      vertex " +
           sc + "\n    endloop\n  endfacet\n";
  }
  out += "endsolid OpenSCAD_Model\n";
  return out;
}

void putFloat(std::string* out, double d) {
  float f = static_cast<float>(d);
  char b[4];
  memcpy(b, &f, 4);
  out->append(b, 4);
}

std::string binaryStl(const Mesh& m) {
  std::string out(80, ' ');
  const char* head = "OpenSCAD Model (scadform)";
  memcpy(&out[0], head, strlen(head));
  uint32_t count = static_cast<uint32_t>(m.triangles.size());
  char c4[4];
  memcpy(c4, &count, 4);
  out.append(c4, 4);
  for (const auto& t : m.triangles) {
    bool ok;
    Vec3 n = unitNormal(m.vertices[t[0]], m.vertices[t[1]], m.vertices[t[2]], &ok);
    if (!ok) n = {0, 0, 0};
    for (double x : n) putFloat(&out, x);
    for (int k = 0; k < 3; ++k) {
      for (double x : m.vertices[t[k]]) putFloat(&out, x);
    }
    out.append(2, '\0');
  }
  return out;
}

std::string off(const Mesh& m) {
  std::string out = "OFF " + std::to_string(m.vertices.size()) + " " +
                    std::to_string(m.triangles.size()) + " 0\n";
  for (const auto& v : m.vertices) out += vertexText(v) + "\n";
  for (const auto& t : m.triangles) {
    out += "3 " + std::to_string(t[0]) + " " + std::to_string(t[1]) + " " + std::to_string(t[2]) +
           "\n";
  }
  return out;
}

std::string obj(const Mesh& m) {
  std::string out = "# OpenSCAD-compatible OBJ written by scadform\n";
  for (const auto& v : m.vertices) out += "v " + vertexText(v) + "\n";
  for (const auto& t : m.triangles) {
    out += "f " + std::to_string(t[0] + 1) + " " + std::to_string(t[1] + 1) + " " +
           std::to_string(t[2] + 1) + "\n";
  }
  return out;
}

}  // namespace

std::string formatMesh(const Mesh& mesh, MeshFormat format) {
  switch (format) {
    case MeshFormat::AsciiStl:
      return asciiStl(mesh);
    case MeshFormat::BinaryStl:
      return binaryStl(mesh);
    case MeshFormat::Off:
      return off(mesh);
    case MeshFormat::Obj:
      return obj(mesh);
  }
  return {};
}

bool writeMeshFile(const Mesh& mesh, const std::string& path, MeshFormat format,
                   std::string* error) {
  std::string data = formatMesh(mesh, format);
  if (path == "-") {
    std::cout.write(data.data(), static_cast<std::streamsize>(data.size()));
    std::cout.flush();
    return static_cast<bool>(std::cout);
  }
  std::string tmp = path + ".tmp" + std::to_string(getpid());
  {
    std::ofstream f(tmp, std::ios::binary);
    if (!f) {
      if (error) *error = "Can't open file \"" + path + "\" for export";
      return false;
    }
    f.write(data.data(), static_cast<std::streamsize>(data.size()));
    f.close();
    if (!f) {
      std::remove(tmp.c_str());
      if (error) *error = "Can't write file \"" + path + "\"";
      return false;
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    if (error) *error = "Can't rename temporary file to \"" + path + "\"";
    return false;
  }
  return true;
}

// ----- reading -------------------------------------------------------------------------

namespace {

bool readAll(const std::string& path, std::string* data) {
  std::ifstream f(path, std::ios::binary);
  if (!f) return false;
  std::ostringstream s;
  s << f.rdbuf();
  *data = s.str();
  return true;
}

bool finite3(const Vec3& v) {
  return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}

bool parseAsciiStl(const std::string& data, const std::string& name, PolyMesh* out,
                   std::string* error) {
  std::istringstream in(data);
  std::string word;
  std::vector<Vec3> tri;
  bool ended = false;
  int line = 1;
  std::string lineText;
  while (std::getline(in, lineText)) {
    std::istringstream ls(lineText);
    if (!(ls >> word)) {
      ++line;
      continue;
    }
    if (word == "vertex") {
      Vec3 v;
      std::string xs[3];
      if (!(ls >> xs[0] >> xs[1] >> xs[2])) {
        *error = "Import file '" + name + "': malformed vertex at line " + std::to_string(line);
        return false;
      }
      for (int i = 0; i < 3; ++i) {
        char* end = nullptr;
        v[i] = strtod(xs[i].c_str(), &end);
        if (!end || *end) {
          *error = "Import file '" + name + "': malformed vertex at line " + std::to_string(line);
          return false;
        }
      }
      if (!finite3(v)) {
        *error = "Import file '" + name + "': non-finite (NaN or infinite) coordinate at line " +
                 std::to_string(line);
        return false;
      }
      tri.push_back(v);
    } else if (word == "endloop") {
      if (tri.size() != 3) {
        *error =
            "Import file '" + name + "': facet without 3 vertices at line " + std::to_string(line);
        return false;
      }
      out->faces.push_back(tri);
      tri.clear();
    } else if (word == "endsolid") {
      ended = true;
    }
    ++line;
  }
  if (!tri.empty() || !ended) {
    *error = "Import file '" + name + "' is truncated (no endsolid)";
    return false;
  }
  return true;
}

bool parseBinaryStl(const std::string& data, const std::string& name, PolyMesh* out,
                    std::string* error) {
  if (data.size() < 84) {
    *error = "Import file '" + name + "' is truncated (shorter than a binary STL header)";
    return false;
  }
  uint32_t count;
  memcpy(&count, data.data() + 80, 4);
  if (data.size() < 84 + 50ull * count) {
    *error = "Import file '" + name + "' is truncated (" + std::to_string(count) +
             " facets announced, " + std::to_string((data.size() - 84) / 50) + " present)";
    return false;
  }
  for (uint32_t i = 0; i < count; ++i) {
    const char* p = data.data() + 84 + 50ull * i + 12;
    std::vector<Vec3> tri(3);
    for (int k = 0; k < 3; ++k) {
      for (int j = 0; j < 3; ++j) {
        float f;
        memcpy(&f, p + 12 * k + 4 * j, 4);
        tri[k][j] = f;
      }
      if (!finite3(tri[k])) {
        *error = "Import file '" + name + "': non-finite (NaN or infinite) coordinate in facet " +
                 std::to_string(i);
        return false;
      }
    }
    out->faces.push_back(std::move(tri));
  }
  return true;
}

bool parseOff(const std::string& data, const std::string& name, PolyMesh* out, std::string* error) {
  // Strip comments, then read tokens.
  std::string clean;
  std::istringstream lines(data);
  std::string l;
  while (std::getline(lines, l)) {
    size_t hash = l.find('#');
    if (hash != std::string::npos) l = l.substr(0, hash);
    clean += l + "\n";
  }
  std::istringstream in(clean);
  std::string head;
  in >> head;
  if (head.size() < 3 || head.compare(head.size() - 3, 3, "OFF") != 0) {
    *error = "Import file '" + name + "' is not an OFF file (no OFF header)";
    return false;
  }
  long nv, nf, ne;
  if (!(in >> nv >> nf)) {
    *error = "Import file '" + name + "' is truncated (no vertex/face counts)";
    return false;
  }
  if (!(in >> ne)) ne = 0;
  if (nv < 0 || nf < 0) {
    *error = "Import file '" + name + "': negative counts";
    return false;
  }
  std::vector<Vec3> v(static_cast<size_t>(nv));
  for (long i = 0; i < nv; ++i) {
    std::string xs[3];
    if (!(in >> xs[0] >> xs[1] >> xs[2])) {
      *error = "Import file '" + name + "' is truncated (" + std::to_string(i) + " of " +
               std::to_string(nv) + " vertices)";
      return false;
    }
    for (int k = 0; k < 3; ++k) v[i][k] = strtod(xs[k].c_str(), nullptr);
    if (!finite3(v[i])) {
      *error = "Import file '" + name + "': non-finite (NaN or infinite) coordinate in vertex " +
               std::to_string(i);
      return false;
    }
    std::string rest;
    // Colors or extra coordinates after x y z on the same line are ignored by reading on.
  }
  for (long i = 0; i < nf; ++i) {
    long n;
    if (!(in >> n)) {
      *error = "Import file '" + name + "' is truncated (" + std::to_string(i) + " of " +
               std::to_string(nf) + " faces)";
      return false;
    }
    std::vector<Vec3> poly;
    for (long k = 0; k < n; ++k) {
      long idx;
      if (!(in >> idx)) {
        *error = "Import file '" + name + "' is truncated in face " + std::to_string(i);
        return false;
      }
      if (idx < 0 || idx >= nv) {
        *error = "Import file '" + name + "': face " + std::to_string(i) + " has vertex index " +
                 std::to_string(idx) + " out of range";
        return false;
      }
      poly.push_back(v[idx]);
    }
    std::string restOfLine;
    std::getline(in, restOfLine);  // optional face colors
    // OFF faces are counter-clockwise from outside, as ours.
    if (poly.size() >= 3) out->faces.push_back(std::move(poly));
  }
  return true;
}

bool parseObj(const std::string& data, const std::string& name, PolyMesh* out, std::string* error) {
  std::istringstream in(data);
  std::string l;
  std::vector<Vec3> v;
  int line = 0;
  while (std::getline(in, l)) {
    ++line;
    std::istringstream ls(l);
    std::string w;
    if (!(ls >> w)) continue;
    if (w == "v") {
      Vec3 p;
      if (!(ls >> p[0] >> p[1] >> p[2]) || !finite3(p)) {
        *error = "Import file '" + name + "': bad vertex at line " + std::to_string(line);
        return false;
      }
      v.push_back(p);
    } else if (w == "f") {
      std::vector<Vec3> poly;
      std::string tok;
      while (ls >> tok) {
        long idx = strtol(tok.c_str(), nullptr, 10);
        if (idx < 0) idx = static_cast<long>(v.size()) + idx + 1;
        if (idx < 1 || idx > static_cast<long>(v.size())) {
          *error =
              "Import file '" + name + "': face index out of range at line " + std::to_string(line);
          return false;
        }
        poly.push_back(v[idx - 1]);
      }
      if (poly.size() >= 3) out->faces.push_back(std::move(poly));
    }
  }
  return true;
}

}  // namespace

bool readPolyMesh(const std::string& path, const std::string& shownName, PolyMesh* out,
                  std::string* error) {
  std::string data;
  if (!readAll(path, &data)) {
    *error = "Can't open import file '" + path + "', import()";
    return false;
  }
  (void)shownName;
  const std::string& name = path;
  std::string lower = path;
  for (auto& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  auto ends = [&](const char* ext) {
    size_t n = strlen(ext);
    return lower.size() >= n && lower.compare(lower.size() - n, n, ext) == 0;
  };
  out->faces.clear();
  bool ok;
  if (ends(".off")) {
    ok = parseOff(data, name, out, error);
  } else if (ends(".obj")) {
    ok = parseObj(data, name, out, error);
  } else {
    // ASCII when it starts with "solid" and the binary size rule does not hold.
    bool binary = true;
    if (data.compare(0, 5, "solid") == 0) {
      binary = false;
      if (data.size() >= 84) {
        uint32_t count;
        memcpy(&count, data.data() + 80, 4);
        if (84 + 50ull * count == data.size()) binary = true;
      }
    }
    ok = binary ? parseBinaryStl(data, name, out, error) : parseAsciiStl(data, name, out, error);
  }
  if (!ok) return false;
  if (out->faces.empty()) {
    *error = "Import file '" + name + "' contains no faces";
    return false;
  }
  return true;
}

bool readMeshFile(const std::string& path, Mesh* mesh, std::string* error) {
  PolyMesh pm;
  std::string err;
  if (!readPolyMesh(path, path, &pm, &err)) {
    if (error) *error = err;
    return false;
  }
  polyMeshToMesh(pm, mesh);
  return true;
}

double meshVolume(const Mesh& m) {
  double vol = 0;
  for (const auto& t : m.triangles) {
    const Vec3 &a = m.vertices[t[0]], &b = m.vertices[t[1]], &c = m.vertices[t[2]];
    vol += a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
           a[2] * (b[0] * c[1] - b[1] * c[0]);
  }
  return vol / 6;
}

double meshArea(const Mesh& m) {
  double area = 0;
  for (const auto& t : m.triangles) {
    const Vec3 &a = m.vertices[t[0]], &b = m.vertices[t[1]], &c = m.vertices[t[2]];
    Vec3 u{b[0] - a[0], b[1] - a[1], b[2] - a[2]}, v{c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    Vec3 n{u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
    area += std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]) / 2;
  }
  return area;
}

std::array<double, 6> meshBounds(const Mesh& m) {
  if (m.vertices.empty()) return {0, 0, 0, 0, 0, 0};
  std::array<double, 6> b{m.vertices[0][0], m.vertices[0][1], m.vertices[0][2],
                          m.vertices[0][0], m.vertices[0][1], m.vertices[0][2]};
  for (const auto& v : m.vertices) {
    for (int i = 0; i < 3; ++i) {
      b[i] = std::min(b[i], v[i]);
      b[i + 3] = std::max(b[i + 3], v[i]);
    }
  }
  return b;
}

}  // namespace csg
