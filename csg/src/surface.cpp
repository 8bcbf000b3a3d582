// surface(file = "x.dat"): a height map as openscad 2021.01 reads it. Each non-empty line not
// starting with '#' is a row (row i at y = i), missing entries are 0 but do not count for the
// minimum; every grid cell becomes four triangles around its centre (at the mean height), and
// the solid is closed by walls down to (minimum - 1) and a flat bottom. `invert` only applies
// to images in openscad, so it does not change a .dat surface.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "twod.h"

namespace csg {

bool surfaceFromFile(const std::string& path, bool center, bool invert, PolyMesh* out,
                     std::string* error) {
  (void)invert;
  out->faces.clear();
  std::ifstream in(path);
  if (!in) {
    *error = "The file '" + path + "' couldn't be opened.";
    return false;
  }
  std::vector<std::vector<double>> rows;
  double minZ = std::numeric_limits<double>::infinity();
  std::string line;
  size_t columns = 0;
  while (std::getline(in, line)) {
    const size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    for (char& c : line)
      if (c == ',' || c == ';' || c == '\t') c = ' ';
    std::istringstream ls(line);
    std::vector<double> row;
    std::string tok;
    while (ls >> tok) {
      char* end = nullptr;
      const double v = std::strtod(tok.c_str(), &end);
      if (end == tok.c_str() || !std::isfinite(v)) break;
      row.push_back(v);
      minZ = std::min(minZ, v);
    }
    columns = std::max(columns, row.size());
    rows.push_back(std::move(row));
  }
  const size_t lines = rows.size();
  if (lines < 2 || columns < 2) return true;  // openscad builds nothing either
  for (auto& r : rows) r.resize(columns, 0.0);
  const double ox = center ? -(double(columns) - 1) / 2 : 0;
  const double oy = center ? -(double(lines) - 1) / 2 : 0;
  const double bottom = minZ - 1;
  auto P = [&](size_t i, size_t j) -> Vec3 { return {ox + double(j), oy + double(i), rows[i][j]}; };

  for (size_t i = 1; i < lines; ++i) {
    for (size_t j = 1; j < columns; ++j) {
      const Vec3 a = P(i - 1, j - 1), b = P(i - 1, j), c = P(i, j), d = P(i, j - 1);
      const Vec3 m{ox + j - 0.5, oy + i - 0.5, (a[2] + b[2] + c[2] + d[2]) / 4};
      out->faces.push_back({a, b, m});
      out->faces.push_back({b, c, m});
      out->faces.push_back({c, d, m});
      out->faces.push_back({d, a, m});
    }
  }
  // The perimeter, counter-clockwise seen from above.
  std::vector<Vec3> rim;
  for (size_t j = 0; j + 1 < columns; ++j) rim.push_back(P(0, j));
  for (size_t i = 0; i + 1 < lines; ++i) rim.push_back(P(i, columns - 1));
  for (size_t j = columns - 1; j > 0; --j) rim.push_back(P(lines - 1, j));
  for (size_t i = lines - 1; i > 0; --i) rim.push_back(P(i, 0));
  Polygon2 base;
  base.sanitized = true;
  Outline2 o;
  for (size_t k = 0; k < rim.size(); ++k) {
    const Vec3& p = rim[k];
    const Vec3& q = rim[(k + 1) % rim.size()];
    const Vec3 pb{p[0], p[1], bottom}, qb{q[0], q[1], bottom};
    out->faces.push_back({pb, qb, q});
    out->faces.push_back({pb, q, p});
    o.points.push_back({p[0], p[1]});
  }
  base.outlines.push_back(o);
  std::vector<Vec2> verts;
  std::vector<std::array<int, 3>> tris;
  triangulate(base, &verts, &tris);
  for (const auto& t : tris) {
    out->faces.push_back({{verts[t[0]][0], verts[t[0]][1], bottom},
                          {verts[t[2]][0], verts[t[2]][1], bottom},
                          {verts[t[1]][0], verts[t[1]][1], bottom}});
  }
  // Walls where the surface meets the bottom collapse; drop those faces as openscad does.
  auto degenerate = [](const std::vector<Vec3>& f) {
    for (size_t i = 0; i < f.size(); ++i)
      if (f[i] == f[(i + 1) % f.size()]) return true;
    return false;
  };
  out->faces.erase(std::remove_if(out->faces.begin(), out->faces.end(), degenerate),
                   out->faces.end());
  orientOutward(out);
  return true;
}

}  // namespace csg
