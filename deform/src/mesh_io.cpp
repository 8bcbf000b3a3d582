// Tet mesh files: the vertex/tet text pair, Medit .mesh, TetGen .node/.ele, legacy VTK.
#include <array>
#include <cmath>
#include <iomanip>

#include "deform/deform.h"
#include "io_util.h"

namespace deform {
namespace {

bool checkTets(const std::string& where, const TetMesh& M, std::string& error) {
  const long long n = M.V.rows();
  for (int t = 0; t < M.T.rows(); ++t)
    for (int c = 0; c < 4; ++c)
      if (M.T(t, c) < 0 || M.T(t, c) >= n) {
        error = where + ": tetrahedron " + std::to_string(t) + " refers to vertex " +
                std::to_string(M.T(t, c)) + ", but there are " + std::to_string(n) + " vertices";
        return false;
      }
  if (M.T.rows() == 0) {
    error = where + ": no tetrahedra";
    return false;
  }
  return true;
}

// Rows of numbers, one row per non-empty line, all rows `cols` wide.
bool readRows(const std::string& path, int cols, bool integers, std::vector<double>& out,
              std::string& error) {
  std::string text;
  if (!io::readFile(path, text, error)) return false;
  std::istringstream lines(text);
  std::string line;
  int lineNo = 0;
  while (std::getline(lines, line)) {
    ++lineNo;
    io::Tokens tk(path, line, '#');
    if (tk.done()) continue;
    if (tk.remaining() != size_t(cols)) {
      error = path + ":" + std::to_string(lineNo) + ": expected " + std::to_string(cols) +
              " numbers, got " + std::to_string(tk.remaining());
      return false;
    }
    for (int c = 0; c < cols; ++c) {
      const std::string& s = tk.peek();
      double v;
      long long iv;
      if (integers ? !io::parseInt(s, iv) : !io::parseDouble(s, v)) {
        error = path + ":" + std::to_string(lineNo) + ": expected " +
                (integers ? "an integer" : "a finite number") + ", got '" + s + "'";
        return false;
      }
      out.push_back(integers ? double(iv) : v);
      tk.skip();
    }
  }
  return true;
}

bool readMedit(const std::string& path, TetMesh& M, std::string& error) {
  std::string text;
  if (!io::readFile(path, text, error)) return false;
  io::Tokens tk(path, text, '#');
  std::string w;
  bool haveV = false, haveT = false;
  int dim = 3;
  while (!tk.done()) {
    tk.word(w, error, "keyword");
    if (w == "MeshVersionFormatted") {
      long long v;
      if (!tk.integer(v, error, "version")) return false;
    } else if (w == "Dimension") {
      long long d;
      if (!tk.integer(d, error, "dimension")) return false;
      if (d != 3) {
        error = tk.where() + ": only 3D .mesh files are supported (Dimension " + std::to_string(d) +
                ")";
        return false;
      }
      dim = int(d);
    } else if (w == "End") {
      break;
    } else {
      // A section: Vertices (dim coords + ref), Tetrahedra (4 + ref), others skipped.
      int per = -1;
      if (w == "Vertices")
        per = dim + 1;
      else if (w == "Tetrahedra")
        per = 5;
      else if (w == "Triangles")
        per = 4;
      else if (w == "Edges")
        per = 3;
      else if (w == "Corners" || w == "RequiredVertices" || w == "Ridges" || w == "RequiredEdges")
        per = 1;
      else if (w == "Quadrilaterals")
        per = 5;
      else if (w == "Hexahedra")
        per = 9;
      else {
        error = tk.where() + ": unknown .mesh keyword '" + w + "'";
        return false;
      }
      long long n;
      if (!tk.integer(n, error, "count")) return false;
      if (n < 0 || n > 100000000 || tk.remaining() < size_t(n * per)) {
        error = tk.where() + ": " + w + " count " + std::to_string(n) +
                " does not match the file (truncated?)";
        return false;
      }
      if (w == "Vertices") {
        M.V.resize(n, 3);
        for (long long i = 0; i < n; ++i) {
          for (int c = 0; c < 3; ++c)
            if (!tk.number(M.V(i, c), error, "vertex coordinate")) return false;
          long long ref;
          if (!tk.integer(ref, error, "vertex reference")) return false;
        }
        haveV = true;
      } else if (w == "Tetrahedra") {
        M.T.resize(n, 4);
        for (long long i = 0; i < n; ++i) {
          for (int c = 0; c < 4; ++c) {
            long long v;
            if (!tk.integer(v, error, "tetrahedron vertex")) return false;
            M.T(i, c) = int(v - 1);
          }
          long long ref;
          if (!tk.integer(ref, error, "tetrahedron reference")) return false;
        }
        haveT = true;
      } else {
        for (long long i = 0; i < n * per; ++i) {
          double v;
          if (!tk.number(v, error, "number")) return false;
        }
      }
    }
  }
  if (!haveV || !haveT) {
    error = path + ": not a tetrahedral .mesh file (missing " +
            std::string(haveV ? "Tetrahedra" : "Vertices") + ")";
    return false;
  }
  return checkTets(path, M, error);
}

std::string sibling(const std::string& path, const std::string& ext) {
  size_t dot = path.find_last_of('.');
  return path.substr(0, dot) + ext;
}

bool readNodeEle(const std::string& path, TetMesh& M, std::string& error) {
  const std::string nodePath = sibling(path, ".node"), elePath = sibling(path, ".ele");
  std::string text;
  if (!io::readFile(nodePath, text, error)) return false;
  io::Tokens tk(nodePath, text, '#');
  long long n, dim, nattr, nbm;
  if (!tk.integer(n, error, "number of points") || !tk.integer(dim, error, "dimension") ||
      !tk.integer(nattr, error, "number of attributes") ||
      !tk.integer(nbm, error, "boundary marker flag"))
    return false;
  if (dim != 3 || n < 0 || nattr < 0 || nbm < 0 || nbm > 1) {
    error = nodePath + ":1: bad .node header (need '<#points> 3 <#attributes> <0|1>')";
    return false;
  }
  M.V.resize(n, 3);
  long long first = 0;
  for (long long i = 0; i < n; ++i) {
    long long idx;
    if (!tk.integer(idx, error, "point index")) return false;
    if (i == 0) first = idx;
    if (idx != first + i || (first != 0 && first != 1)) {
      error = tk.where() + ": point index " + std::to_string(idx) + " out of sequence";
      return false;
    }
    for (int c = 0; c < 3; ++c)
      if (!tk.number(M.V(i, c), error, "point coordinate")) return false;
    for (long long a = 0; a < nattr + nbm; ++a) {
      double v;
      if (!tk.number(v, error, "point attribute")) return false;
    }
  }
  if (!io::readFile(elePath, text, error)) return false;
  io::Tokens te(elePath, text, '#');
  long long m, corners, tattr;
  if (!te.integer(m, error, "number of tetrahedra") ||
      !te.integer(corners, error, "nodes per tetrahedron") ||
      !te.integer(tattr, error, "number of attributes"))
    return false;
  if (m < 0 || (corners != 4 && corners != 10) || tattr < 0) {
    error = elePath + ":1: bad .ele header (need '<#tets> 4|10 <#attributes>')";
    return false;
  }
  M.T.resize(m, 4);
  for (long long t = 0; t < m; ++t) {
    long long idx;
    if (!te.integer(idx, error, "tetrahedron index")) return false;
    for (long long c = 0; c < corners; ++c) {
      long long v;
      if (!te.integer(v, error, "tetrahedron vertex")) return false;
      if (c < 4) M.T(t, c) = int(v - first);
    }
    for (long long a = 0; a < tattr; ++a) {
      double v;
      if (!te.number(v, error, "tetrahedron attribute")) return false;
    }
  }
  return checkTets(elePath, M, error);
}

bool readVtk(const std::string& path, TetMesh& M, std::string& error) {
  std::string text;
  if (!io::readFile(path, text, error)) return false;
  if (text.compare(0, 23, "# vtk DataFile Version ") != 0) {
    error = path + ":1: not a legacy VTK file";
    return false;
  }
  text = text.substr(text.find('\n') == std::string::npos ? text.size() : text.find('\n') + 1);
  // Line 2 is a free title: drop it too, but keep line numbers right for messages.
  size_t nl = text.find('\n');
  std::string rest = nl == std::string::npos ? "" : text.substr(nl + 1);
  io::Tokens tk(path, "\n\n" + rest);
  std::string w;
  if (!tk.word(w, error, "ASCII") || w != "ASCII") {
    error = path + ": only ASCII legacy VTK files are supported";
    return false;
  }
  if (!tk.word(w, error, "DATASET") || w != "DATASET" || !tk.word(w, error, "type") ||
      w != "UNSTRUCTURED_GRID") {
    error = tk.where() + ": expected DATASET UNSTRUCTURED_GRID";
    return false;
  }
  std::vector<std::array<int, 4>> tets;
  std::vector<long long> cellSizes;
  std::vector<std::vector<long long>> cells;
  bool haveP = false, haveC = false, haveT = false;
  while (!tk.done()) {
    tk.word(w, error, "keyword");
    if (w == "POINTS") {
      long long n;
      if (!tk.integer(n, error, "number of points") || !tk.word(w, error, "type")) return false;
      if (n < 0 || tk.remaining() < size_t(3 * n)) {
        error = tk.where() + ": POINTS count does not match the file (truncated?)";
        return false;
      }
      M.V.resize(n, 3);
      for (long long i = 0; i < n; ++i)
        for (int c = 0; c < 3; ++c)
          if (!tk.number(M.V(i, c), error, "point coordinate")) return false;
      haveP = true;
    } else if (w == "CELLS") {
      long long n, size;
      if (!tk.integer(n, error, "number of cells") || !tk.integer(size, error, "cell list size"))
        return false;
      if (n < 0 || size < 0 || tk.remaining() < size_t(size)) {
        error = tk.where() + ": CELLS size does not match the file (truncated?)";
        return false;
      }
      cells.resize(n);
      for (long long i = 0; i < n; ++i) {
        long long k;
        if (!tk.integer(k, error, "cell size")) return false;
        if (k < 0 || k > 1000) {
          error = tk.where() + ": bad cell size " + std::to_string(k);
          return false;
        }
        cells[i].resize(k);
        for (long long c = 0; c < k; ++c)
          if (!tk.integer(cells[i][c], error, "cell vertex")) return false;
      }
      haveC = true;
    } else if (w == "CELL_TYPES") {
      long long n;
      if (!tk.integer(n, error, "number of cell types")) return false;
      if (n != (long long)cells.size()) {
        error = tk.where() + ": CELL_TYPES count differs from CELLS count";
        return false;
      }
      for (long long i = 0; i < n; ++i) {
        long long type;
        if (!tk.integer(type, error, "cell type")) return false;
        if (type == 10) {
          if (cells[i].size() != 4) {
            error = tk.where() + ": tetrahedron cell " + std::to_string(i) + " has " +
                    std::to_string(cells[i].size()) + " vertices";
            return false;
          }
          tets.push_back({int(cells[i][0]), int(cells[i][1]), int(cells[i][2]), int(cells[i][3])});
        }
      }
      haveT = true;
    } else {
      break;  // POINT_DATA / CELL_DATA and beyond: not needed
    }
  }
  if (!haveP || !haveC || !haveT) {
    error = path + ": VTK file lacks POINTS, CELLS or CELL_TYPES";
    return false;
  }
  M.T.resize(tets.size(), 4);
  for (size_t t = 0; t < tets.size(); ++t)
    for (int c = 0; c < 4; ++c) M.T(t, c) = tets[t][c];
  return checkTets(path, M, error);
}

}  // namespace

bool readTetMeshText(const std::string& verticesPath, const std::string& tetsPath, TetMesh& M,
                     std::string& error) {
  std::vector<double> v, t;
  if (!readRows(verticesPath, 3, false, v, error)) return false;
  if (!readRows(tetsPath, 4, true, t, error)) return false;
  if (v.empty()) {
    error = verticesPath + ": no vertices";
    return false;
  }
  M.V.resize(v.size() / 3, 3);
  for (size_t i = 0; i < v.size(); ++i) M.V(i / 3, i % 3) = v[i];
  M.T.resize(t.size() / 4, 4);
  for (size_t i = 0; i < t.size(); ++i) M.T(i / 4, i % 4) = int(t[i]);
  return checkTets(tetsPath, M, error);
}

bool readTetMesh(const std::string& path, TetMesh& M, std::string& error) {
  const std::string ext = io::extension(path);
  if (ext == ".mesh") return readMedit(path, M, error);
  if (ext == ".node" || ext == ".ele") return readNodeEle(path, M, error);
  if (ext == ".vtk") return readVtk(path, M, error);
  error = path + ": unknown tet mesh format '" + ext + "' (expected .mesh, .node/.ele or .vtk)";
  return false;
}

bool writeTetMeshText(const std::string& verticesPath, const std::string& tetsPath,
                      const TetMesh& M, std::string& error) {
  io::OutFile fv(verticesPath), ft(tetsPath);
  if (!fv.ok()) return error = fv.openError(), false;
  if (!ft.ok()) return error = ft.openError(), false;
  std::ostream& ov = fv.stream();
  ov << std::setprecision(17);
  for (int i = 0; i < M.V.rows(); ++i)
    ov << M.V(i, 0) << ' ' << M.V(i, 1) << ' ' << M.V(i, 2) << '\n';
  std::ostream& ot = ft.stream();
  for (int t = 0; t < M.T.rows(); ++t)
    ot << M.T(t, 0) << ' ' << M.T(t, 1) << ' ' << M.T(t, 2) << ' ' << M.T(t, 3) << '\n';
  return fv.commit(error) && ft.commit(error);
}

bool writeTetMesh(const std::string& path, const TetMesh& M, std::string& error) {
  const std::string ext = io::extension(path);
  if (ext == ".stl" || ext == ".off" || ext == ".obj")
    return writeSurface(path, boundarySurface(M), error);
  if (ext == ".node" || ext == ".ele") {
    io::OutFile fn(sibling(path, ".node")), fe(sibling(path, ".ele"));
    if (!fn.ok()) return error = fn.openError(), false;
    if (!fe.ok()) return error = fe.openError(), false;
    std::ostream& on = fn.stream();
    on << std::setprecision(17);
    on << M.V.rows() << " 3 0 0\n";
    for (int i = 0; i < M.V.rows(); ++i)
      on << i << ' ' << M.V(i, 0) << ' ' << M.V(i, 1) << ' ' << M.V(i, 2) << '\n';
    std::ostream& oe = fe.stream();
    oe << M.T.rows() << " 4 0\n";
    for (int t = 0; t < M.T.rows(); ++t)
      oe << t << ' ' << M.T(t, 0) << ' ' << M.T(t, 1) << ' ' << M.T(t, 2) << ' ' << M.T(t, 3)
         << '\n';
    return fn.commit(error) && fe.commit(error);
  }
  io::OutFile f(path);
  if (!f.ok()) return error = f.openError(), false;
  std::ostream& o = f.stream();
  o << std::setprecision(17);
  if (ext == ".mesh") {
    o << "MeshVersionFormatted 1\nDimension 3\nVertices\n" << M.V.rows() << '\n';
    for (int i = 0; i < M.V.rows(); ++i)
      o << M.V(i, 0) << ' ' << M.V(i, 1) << ' ' << M.V(i, 2) << " 0\n";
    o << "Tetrahedra\n" << M.T.rows() << '\n';
    for (int t = 0; t < M.T.rows(); ++t)
      o << M.T(t, 0) + 1 << ' ' << M.T(t, 1) + 1 << ' ' << M.T(t, 2) + 1 << ' ' << M.T(t, 3) + 1
        << " 0\n";
    o << "End\n";
  } else if (ext == ".vtk") {
    o << "# vtk DataFile Version 3.0\nscadform tetrahedral mesh\nASCII\n"
         "DATASET UNSTRUCTURED_GRID\nPOINTS "
      << M.V.rows() << " double\n";
    for (int i = 0; i < M.V.rows(); ++i)
      o << M.V(i, 0) << ' ' << M.V(i, 1) << ' ' << M.V(i, 2) << '\n';
    o << "CELLS " << M.T.rows() << ' ' << 5 * M.T.rows() << '\n';
    for (int t = 0; t < M.T.rows(); ++t)
      o << "4 " << M.T(t, 0) << ' ' << M.T(t, 1) << ' ' << M.T(t, 2) << ' ' << M.T(t, 3) << '\n';
    o << "CELL_TYPES " << M.T.rows() << '\n';
    for (int t = 0; t < M.T.rows(); ++t) o << "10\n";
  } else {
    error = path + ": unknown output format '" + ext +
            "' (expected .mesh, .node, .ele, .vtk, .stl, .off or .obj)";
    return false;
  }
  return f.commit(error);
}

}  // namespace deform
