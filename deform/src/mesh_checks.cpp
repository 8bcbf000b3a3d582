// Surface cleaning and the checks run before TetGen; boundary extraction and volumes.
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <sstream>
#include <unordered_map>

#include "deform/deform.h"

namespace deform {
namespace {

std::string pointText(const Eigen::MatrixXd& V, int i) {
  std::ostringstream s;
  s << "(" << V(i, 0) << ", " << V(i, 1) << ", " << V(i, 2) << ")";
  return s.str();
}

long long edgeKey(int a, int b) { return (long long)a << 32 | (unsigned)b; }

}  // namespace

Eigen::MatrixXi boundaryFaces(const Eigen::MatrixXi& T) {
  // Outward faces of a positively oriented tet (a,b,c,d), one per opposite corner.
  static const int face[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};
  struct Entry {
    std::array<int, 3> key;
    int tet, f;
  };
  std::vector<Entry> all;
  all.reserve(size_t(T.rows()) * 4);
  for (int t = 0; t < T.rows(); ++t)
    for (int f = 0; f < 4; ++f) {
      std::array<int, 3> k = {T(t, face[f][0]), T(t, face[f][1]), T(t, face[f][2])};
      std::sort(k.begin(), k.end());
      all.push_back({k, t, f});
    }
  std::sort(all.begin(), all.end(), [](const Entry& a, const Entry& b) {
    return a.key != b.key ? a.key < b.key : a.tet < b.tet;
  });
  std::vector<std::array<int, 3>> out;
  for (size_t i = 0; i < all.size();) {
    size_t j = i;
    while (j < all.size() && all[j].key == all[i].key) ++j;
    if (j - i == 1) {
      const Entry& e = all[i];
      out.push_back({T(e.tet, face[e.f][0]), T(e.tet, face[e.f][1]), T(e.tet, face[e.f][2])});
    }
    i = j;
  }
  Eigen::MatrixXi F(out.size(), 3);
  for (size_t f = 0; f < out.size(); ++f)
    for (int c = 0; c < 3; ++c) F(f, c) = out[f][c];
  return F;
}

TriSurface boundarySurface(const TetMesh& M) {
  TriSurface S;
  S.V = M.V;
  S.F = boundaryFaces(M.T);
  std::vector<int> map;
  return cleanSurface(S, &map);
}

Eigen::VectorXd tetVolumes(const TetMesh& M) {
  Eigen::VectorXd vol(M.T.rows());
  for (int t = 0; t < M.T.rows(); ++t) {
    Eigen::Vector3d a = M.V.row(M.T(t, 0)), b = M.V.row(M.T(t, 1)), c = M.V.row(M.T(t, 2)),
                    d = M.V.row(M.T(t, 3));
    vol(t) = (b - a).cross(c - a).dot(d - a) / 6.0;
  }
  return vol;
}

double enclosedVolume(const TriSurface& S) {
  double v = 0;
  for (int f = 0; f < S.F.rows(); ++f) {
    Eigen::Vector3d a = S.V.row(S.F(f, 0)), b = S.V.row(S.F(f, 1)), c = S.V.row(S.F(f, 2));
    v += a.dot(b.cross(c));
  }
  return v / 6.0;
}

TriSurface cleanSurface(const TriSurface& S, std::vector<int>* oldToNew) {
  // Merge identical coordinates (first occurrence wins), then keep referenced vertices in
  // their original order.
  std::map<std::array<double, 3>, int> seen;
  std::vector<int> rep(S.V.rows());
  for (int i = 0; i < S.V.rows(); ++i) {
    std::array<double, 3> p = {S.V(i, 0), S.V(i, 1), S.V(i, 2)};
    for (double& c : p)
      if (c == 0) c = 0;  // -0 and +0 are the same point
    rep[i] = seen.emplace(p, i).first->second;
  }
  std::vector<std::array<int, 3>> faces;
  std::vector<char> used(S.V.rows(), 0);
  for (int f = 0; f < S.F.rows(); ++f) {
    std::array<int, 3> t = {rep[S.F(f, 0)], rep[S.F(f, 1)], rep[S.F(f, 2)]};
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) continue;
    faces.push_back(t);
    for (int v : t) used[v] = 1;
  }
  std::vector<int> newIndex(S.V.rows(), -1);
  int n = 0;
  for (int i = 0; i < S.V.rows(); ++i)
    if (used[i]) newIndex[i] = n++;
  TriSurface out;
  out.V.resize(n, 3);
  for (int i = 0; i < S.V.rows(); ++i)
    if (used[i]) out.V.row(newIndex[i]) = S.V.row(i);
  out.F.resize(faces.size(), 3);
  for (size_t f = 0; f < faces.size(); ++f)
    for (int c = 0; c < 3; ++c) out.F(f, c) = newIndex[faces[f][c]];
  if (oldToNew) {
    oldToNew->assign(S.V.rows(), -1);
    for (int i = 0; i < S.V.rows(); ++i) (*oldToNew)[i] = newIndex[rep[i]];
  }
  return out;
}

bool checkClosedManifold(const TriSurface& S, std::string& error) {
  if (S.F.rows() == 0) {
    error = "surface has no triangles";
    return false;
  }
  if (S.F.rows() < 4) {
    error = "surface is not closed: only " + std::to_string(S.F.rows()) + " triangle(s)";
    return false;
  }
  // Every directed edge once, and its reverse once: closed, edge-manifold, consistently oriented.
  std::unordered_map<long long, int> directed;
  directed.reserve(size_t(S.F.rows()) * 3);
  for (int f = 0; f < S.F.rows(); ++f)
    for (int c = 0; c < 3; ++c) {
      int a = S.F(f, c), b = S.F(f, (c + 1) % 3);
      if (!directed.emplace(edgeKey(a, b), f).second) {
        error = "surface is not manifold or not consistently oriented: edge " + pointText(S.V, a) +
                " - " + pointText(S.V, b) + " is used twice in the same direction (triangles " +
                std::to_string(directed[edgeKey(a, b)]) + " and " + std::to_string(f) + ")";
        return false;
      }
    }
  for (const auto& e : directed) {
    int a = int(e.first >> 32), b = int(e.first & 0xffffffff);
    if (!directed.count(edgeKey(b, a))) {
      error = "surface is not closed: edge " + pointText(S.V, a) + " - " + pointText(S.V, b) +
              " of triangle " + std::to_string(e.second) + " is a boundary edge (one triangle)";
      return false;
    }
  }
  // Vertex manifold: the triangles around each vertex form one fan. Walk it from one triangle:
  // from triangle (v, a, b) the next is the triangle holding directed edge (v, b).
  std::vector<int> degree(S.V.rows(), 0), firstFace(S.V.rows(), -1);
  for (int f = 0; f < S.F.rows(); ++f)
    for (int c = 0; c < 3; ++c) {
      ++degree[S.F(f, c)];
      if (firstFace[S.F(f, c)] < 0) firstFace[S.F(f, c)] = f;
    }
  for (int v = 0; v < S.V.rows(); ++v) {
    if (degree[v] == 0) continue;
    int f = firstFace[v], steps = 0;
    do {
      int c = 0;
      while (S.F(f, c) != v) ++c;
      int b = S.F(f, (c + 2) % 3);
      f = directed.at(edgeKey(v, b));
      ++steps;
    } while (f != firstFace[v] && steps <= degree[v]);
    if (steps != degree[v]) {
      error = "surface is not manifold at vertex " + pointText(S.V, v) +
              " (two sheets of surface touch there)";
      return false;
    }
  }
  return true;
}

}  // namespace deform

namespace deform {

TriSurface mergeCloseVertices(const TriSurface& S, double tolerance, int& merged) {
  // Sweep along x: candidates for a pair are within `tolerance` in x. Union to the lowest index
  // so the first occurrence keeps its row.
  const int n = int(S.V.rows());
  std::vector<int> order(n), parent(n);
  for (int i = 0; i < n; ++i) order[i] = parent[i] = i;
  std::sort(order.begin(), order.end(), [&](int a, int b) { return S.V(a, 0) < S.V(b, 0); });
  auto find = [&](int a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  };
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n && S.V(order[b], 0) - S.V(order[a], 0) <= tolerance; ++b)
      if ((S.V.row(order[a]) - S.V.row(order[b])).norm() <= tolerance) {
        int ra = find(order[a]), rb = find(order[b]);
        if (ra != rb) parent[std::max(ra, rb)] = std::min(ra, rb);
      }
  merged = 0;
  TriSurface T = S;
  for (int i = 0; i < n; ++i) {
    int r = find(i);
    if (r != i) {
      ++merged;
      T.V.row(i) = S.V.row(r);  // identical coordinates: cleanSurface merges them
    }
  }
  return merged ? cleanSurface(T) : S;
}

bool prepareSurface(const TriSurface& in, int maxFaces, TriSurface& out,
                    std::vector<std::string>& notes, std::string& error) {
  TriSurface S = cleanSurface(in);
  if (S.F.rows() == 0) {
    error = "surface has no (non-degenerate) triangles";
    return false;
  }
  // TetGen merges points closer than about 1e-8 of the bounding box (and would then renumber
  // the input): merge them first.
  const double diag = (S.V.colwise().maxCoeff() - S.V.colwise().minCoeff()).norm();
  int merged = 0;
  S = mergeCloseVertices(S, 1e-8 * diag, merged);
  if (merged > 0)
    notes.push_back("merged " + std::to_string(merged) + " nearly coincident vertices");
  if (S.F.rows() == 0) {
    error = "surface has no (non-degenerate) triangles";
    return false;
  }
  if (!checkClosedManifold(S, error)) return false;
  TriSurface R;
  int removed = 0;
  if (!repairDegenerateFaces(S, R, removed, error)) return false;
  if (removed > 0) {
    notes.push_back("repaired " + std::to_string(removed) + " degenerate (zero-area) triangle(s)");
    S = cleanSurface(R);
    if (!checkClosedManifold(S, error)) {
      error = "after removing degenerate triangles: " + error;
      return false;
    }
  }
  if (maxFaces > 0 && S.F.rows() > maxFaces) {
    TriSurface simple;
    if (!simplifySurface(S, maxFaces, simple, error)) return false;
    notes.push_back("simplified the surface from " + std::to_string(S.F.rows()) + " to " +
                    std::to_string(simple.F.rows()) + " triangles (--max-faces " +
                    std::to_string(maxFaces) + ")");
    S = cleanSurface(simple);
    if (!checkClosedManifold(S, error)) {
      error = "after simplification: " + error;
      return false;
    }
  }
  if (!checkNoSelfIntersection(S, error)) return false;
  const double vol = enclosedVolume(S);
  if (!(std::abs(vol) > 0)) {
    error = "surface encloses no volume";
    return false;
  }
  if (vol < 0) S.F.col(1).swap(S.F.col(2));  // outward
  out = S;
  return true;
}

}  // namespace deform
