// TetGen on a closed surface, with handle points inserted as vertices; nearest-vertex handle
// placement for meshes that cannot take inserted points (voxel grids, fixed meshes).
//
// Handles and bone samples go to TetGen as isolated input points after the surface vertices,
// so with `Y` (no boundary splitting) and `z` (zero-based) every input point keeps its row:
// surface vertices are rows [0, n), handle points follow, Steiner points come last. That is
// checked after the run rather than trusted, because other switches (or a TetGen that merges
// near-duplicate points) would renumber silently.
#include <sys/wait.h>
#include <unistd.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <sstream>

#include "deform/deform.h"
#include "tetgen.h"

namespace deform {
namespace {

std::string pointText(const Eigen::Vector3d& p) {
  std::ostringstream s;
  s << "(" << p.x() << ", " << p.y() << ", " << p.z() << ")";
  return s.str();
}

const char* tetgenErrorText(int code) {
  switch (code) {
    case 1:
      return "out of memory";
    case 2:
      return "internal error";
    case 3:
      return "the input surface intersects itself";
    case 4:
      return "the input has a very small feature (edges or faces too close)";
    case 5:
      return "two input facets are very close to each other";
    case 10:
      return "the input is invalid";
    default:
      return "unknown error";
  }
}

// TetGen prints to stdout (even with Q on errors). Route fd 1 to a temporary file for the call
// so `-o -` output stays clean, and keep the text for the error message.
class StdoutCapture {
 public:
  StdoutCapture() {
    std::fflush(stdout);
    tmp_ = std::tmpfile();
    saved_ = ::dup(1);
    if (tmp_ && saved_ >= 0) ::dup2(::fileno(tmp_), 1);
  }
  ~StdoutCapture() { restore(); }
  std::string restore() {
    std::string text;
    if (saved_ >= 0) {
      std::fflush(stdout);
      ::dup2(saved_, 1);
      ::close(saved_);
      saved_ = -1;
    }
    if (tmp_) {
      std::rewind(tmp_);
      char buf[4096];
      size_t n;
      while ((n = std::fread(buf, 1, sizeof buf, tmp_)) > 0 && text.size() < 100000)
        text.append(buf, n);
      std::fclose(tmp_);
      tmp_ = nullptr;
    }
    return text;
  }

 private:
  FILE* tmp_ = nullptr;
  int saved_ = -1;
};

std::string lastLines(const std::string& text, int n) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  std::string l;
  while (std::getline(in, l))
    if (l.find_first_not_of(" \t\r") != std::string::npos) lines.push_back(l);
  std::string out;
  for (size_t i = lines.size() > size_t(n) ? lines.size() - n : 0; i < lines.size(); ++i)
    out += (out.empty() ? "" : " | ") + lines[i];
  return out;
}

// TetGen's output, copied out of its tetgenio.
struct TetgenResult {
  std::vector<double> points;  // 3 per point
  std::vector<int> tets;       // 4 per tet (corner nodes only), zero-based
};

bool writeAll(int fd, const void* data, size_t n) {
  const char* p = static_cast<const char*>(data);
  while (n > 0) {
    ssize_t k = ::write(fd, p, n);
    if (k < 0 && errno == EINTR) continue;
    if (k <= 0) return false;
    p += k;
    n -= size_t(k);
  }
  return true;
}

// Runs TetGen in a forked child so that its assertion failures and crashes (some switch
// combinations segfault inside TetGen 1.5) become error messages instead of killing the
// caller. The child sends the mesh back through a pipe: int32 status, then either
// (int64 #points, int64 #tets, points, tets) or (int64 length, message).
bool runTetgen(char* switches, tetgenio& in, TetgenResult& res, std::string& error) {
  int fds[2];
  if (::pipe(fds) != 0) {
    error = std::string("cannot start TetGen: pipe: ") + std::strerror(errno);
    return false;
  }
  std::fflush(stdout);
  std::fflush(stderr);
  pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    error = std::string("cannot start TetGen: fork: ") + std::strerror(errno);
    return false;
  }
  if (pid == 0) {
    ::close(fds[0]);
    int32_t status = 0;
    std::string message;
    tetgenio out;
    {
      StdoutCapture capture;  // TetGen prints to stdout even with Q
      try {
        tetrahedralize(switches, &in, &out);
      } catch (int code) {
        status = code == 0 ? -1 : code;
        message = lastLines(capture.restore(), 3);
      } catch (...) {
        status = -1;
      }
    }
    bool ok = writeAll(fds[1], &status, sizeof status);
    if (status == 0) {
      int64_t np = out.numberofpoints, nt = out.tetrahedronlist ? out.numberoftetrahedra : 0;
      std::vector<int32_t> tets(size_t(nt) * 4);
      for (int64_t t = 0; t < nt; ++t)
        for (int c = 0; c < 4; ++c)
          tets[4 * t + c] = out.tetrahedronlist[t * out.numberofcorners + c] - out.firstnumber;
      ok = ok && writeAll(fds[1], &np, sizeof np) && writeAll(fds[1], &nt, sizeof nt) &&
           writeAll(fds[1], out.pointlist, sizeof(double) * 3 * np) &&
           writeAll(fds[1], tets.data(), sizeof(int32_t) * tets.size());
    } else {
      int64_t len = int64_t(message.size());
      ok = ok && writeAll(fds[1], &len, sizeof len) && writeAll(fds[1], message.data(), len);
    }
    ::close(fds[1]);
    ::_exit(ok ? 0 : 3);
  }
  ::close(fds[1]);
  std::string buf;
  char chunk[65536];
  for (;;) {
    ssize_t k = ::read(fds[0], chunk, sizeof chunk);
    if (k < 0 && errno == EINTR) continue;
    if (k <= 0) break;
    buf.append(chunk, size_t(k));
  }
  ::close(fds[0]);
  int wstatus = 0;
  while (::waitpid(pid, &wstatus, 0) < 0 && errno == EINTR) {
  }
  if (WIFSIGNALED(wstatus)) {
    error = std::string("TetGen crashed (") + strsignal(WTERMSIG(wstatus)) + ")";
    return false;
  }
  size_t pos = 0;
  auto take = [&](void* dst, size_t n) {
    if (buf.size() - pos < n) return false;
    std::memcpy(dst, buf.data() + pos, n);
    pos += n;
    return true;
  };
  int32_t status;
  if (!WIFEXITED(wstatus) || WEXITSTATUS(wstatus) != 0 || !take(&status, sizeof status)) {
    error = "TetGen did not return a result";
    return false;
  }
  if (status != 0) {
    int64_t len = 0;
    std::string said;
    if (take(&len, sizeof len) && len >= 0 && size_t(len) <= buf.size() - pos)
      said = buf.substr(pos, size_t(len));
    error = "TetGen failed (code " + std::to_string(status) + "): " + tetgenErrorText(status) +
            (said.empty() ? "" : " [TetGen: " + said + "]");
    return false;
  }
  int64_t np, nt;
  if (!take(&np, sizeof np) || !take(&nt, sizeof nt) || np < 0 || nt < 0 ||
      buf.size() - pos != size_t(np) * 3 * sizeof(double) + size_t(nt) * 4 * sizeof(int32_t)) {
    error = "TetGen returned a malformed result";
    return false;
  }
  res.points.resize(size_t(np) * 3);
  take(res.points.data(), res.points.size() * sizeof(double));
  std::vector<int32_t> tets(size_t(nt) * 4);
  take(tets.data(), tets.size() * sizeof(int32_t));
  res.tets.assign(tets.begin(), tets.end());
  return true;
}

// Barycentric coordinates (u, v, w) of the point of triangle abc closest to p, by the usual
// case split over the triangle's Voronoi regions (vertices, edges, interior).
Eigen::Vector3d closestBarycentric(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                   const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return {1, 0, 0};
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return {0, 1, 0};
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) {
    double t = d1 / (d1 - d3);
    return {1 - t, t, 0};
  }
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return {0, 0, 1};
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) {
    double t = d2 / (d2 - d6);
    return {1 - t, 0, t};
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    double t = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return {0, 1 - t, t};
  }
  const double denom = 1.0 / (va + vb + vc);
  const double v = vb * denom, w = vc * denom;
  return {1 - v - w, v, w};
}

// Nearest triangle of (V, F) to p and the barycentric coordinates of the closest point.
int nearestFace(const std::vector<Eigen::Vector3d>& V, const std::vector<std::array<int, 3>>& F,
                const Eigen::Vector3d& p, Eigen::Vector3d& bary, double& dist) {
  int best = -1;
  dist = std::numeric_limits<double>::infinity();
  for (size_t f = 0; f < F.size(); ++f) {
    const Eigen::Vector3d &a = V[F[f][0]], &b = V[F[f][1]], &c = V[F[f][2]];
    Eigen::Vector3d l = closestBarycentric(p, a, b, c);
    double d = (l(0) * a + l(1) * b + l(2) * c - p).norm();
    if (d < dist) dist = d, best = int(f), bary = l;
  }
  return best;
}

double surfaceDistance(const TriSurface& S, const Eigen::Vector3d& p) {
  std::vector<Eigen::Vector3d> V;
  for (int i = 0; i < S.V.rows(); ++i) V.push_back(S.V.row(i).transpose());
  std::vector<std::array<int, 3>> F;
  for (int f = 0; f < S.F.rows(); ++f) F.push_back({S.F(f, 0), S.F(f, 1), S.F(f, 2)});
  Eigen::Vector3d bary;
  double d;
  nearestFace(V, F, p, bary, d);
  return d;
}

// The shortest edge of triangle t.
double shortestEdge(const std::vector<Eigen::Vector3d>& V, const std::array<int, 3>& t) {
  double h = std::numeric_limits<double>::infinity();
  for (int c = 0; c < 3; ++c) h = std::min(h, (V[t[c]] - V[t[(c + 1) % 3]]).norm());
  return h;
}

// True when the triangles around vertex v are within about 25 degrees of one plane (moving v a
// little then changes the shape only a little; a corner or crease vertex must stay).
bool flatAround(const std::vector<Eigen::Vector3d>& V, const std::vector<std::array<int, 3>>& F,
                int v) {
  std::vector<Eigen::Vector3d> normals;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const auto& t : F)
    if (t[0] == v || t[1] == v || t[2] == v) {
      const Eigen::Vector3d n = (V[t[1]] - V[t[0]]).cross(V[t[2]] - V[t[0]]);
      if (n.norm() > 0) normals.push_back(n.normalized());
      sum += n;
    }
  if (normals.empty() || !(sum.norm() > 0)) return false;
  sum.normalize();
  for (const Eigen::Vector3d& n : normals)
    if (n.dot(sum) < std::cos(25.0 * M_PI / 180.0)) return false;
  return true;
}

// Make p a vertex of the surface and return its index. Where p falls relative to its nearest
// triangle decides how, so that no tiny edge or needle triangle appears (those become sliver
// tets with huge cotangent weights, and the bilaplacian of such a mesh is numerically
// indefinite): closer than a third of the triangle's shortest edge to a corner that no other
// handle uses (and, unless it is that close already, lies in a nearly flat part of the surface),
// that corner moves to p; closer than a fifth of it to an edge, both triangles of
// that edge are split in two; otherwise the triangle is split in three. Orientation is kept.
// `pinned` marks vertices that must not move (handles placed before); it grows with V.
int splitSurfaceAt(std::vector<Eigen::Vector3d>& V, std::vector<std::array<int, 3>>& F,
                   std::vector<char>& pinned, const Eigen::Vector3d& p) {
  Eigen::Vector3d bary;
  double d;
  int f = nearestFace(V, F, p, bary, d);
  const std::array<int, 3> t = F[f];
  const Eigen::Vector3d q = bary(0) * V[t[0]] + bary(1) * V[t[1]] + bary(2) * V[t[2]];
  const double h = shortestEdge(V, t);
  pinned.resize(V.size(), 0);
  int corner = -1;
  for (int c = 0; c < 3; ++c)
    if (!pinned[t[c]] && (q - V[t[c]]).norm() < h / 3.0 &&
        (corner < 0 || (q - V[t[c]]).norm() < (q - V[t[corner]]).norm()))
      corner = c;
  // a move of a hundredth of an edge changes nothing; a larger one only where the surface is
  // flat (not at a crease or a corner of the solid)
  if (corner >= 0 && (p - V[t[corner]]).norm() > 0.01 * h && !flatAround(V, F, t[corner]))
    corner = -1;
  if (corner >= 0) {
    V[t[corner]] = p;
    pinned[t[corner]] = 1;
    return t[corner];
  }
  // distance from q to the edge opposite each corner
  int small = -1;
  double best = h / 5.0;
  for (int c = 0; c < 3; ++c) {
    const Eigen::Vector3d &a = V[t[(c + 1) % 3]], &b = V[t[(c + 2) % 3]];
    const double de = (q - a).cross(b - a).norm() / std::max((b - a).norm(), 1e-300);
    if (de < best) best = de, small = c;
  }
  const int k = int(V.size());
  V.push_back(p);
  pinned.push_back(1);
  if (small < 0) {
    F[f] = {t[0], t[1], k};
    F.push_back({t[1], t[2], k});
    F.push_back({t[2], t[0], k});
    return k;
  }
  // On the edge opposite corner `small`: (a, b) in this triangle's order.
  const int a = t[(small + 1) % 3], b = t[(small + 2) % 3], c = t[small];
  F[f] = {a, k, c};
  F.push_back({k, b, c});
  for (size_t g = 0; g < F.size(); ++g) {
    const std::array<int, 3> u = F[g];
    for (int e = 0; e < 3; ++e)
      if (u[e] == b && u[(e + 1) % 3] == a) {  // the neighbour holds the edge as (b, a)
        const int o = u[(e + 2) % 3];
        F[g] = {b, k, o};
        F.push_back({k, a, o});
        return k;
      }
  }
  return k;
}

}  // namespace

bool tetrahedralizeSurface(const TriSurface& input, const HandleGeometry& H,
                           const TetgenOptions& opt, TetMesh& M, HandleVertices& hv,
                           int& surfaceVertexCount, std::vector<std::string>& notes,
                           std::string& error) {
  // `original`: cleaned, repaired, checked, outward; handles are judged inside or outside
  // against it. S: what TetGen gets (simplified when too large).
  TriSurface original;
  if (!prepareSurface(input, 0, original, notes, error)) return false;
  TriSurface S = original;
  bool simplified = false;
  if (opt.maxFaces > 0 && S.F.rows() > opt.maxFaces) {
    std::vector<std::string> more;
    if (!prepareSurface(original, opt.maxFaces, S, more, error)) {
      error = "after simplification: " + error;
      return false;
    }
    notes.insert(notes.end(), more.begin(), more.end());
    simplified = true;
  }

  const int n = int(S.V.rows());
  const double diag = (S.V.colwise().maxCoeff() - S.V.colwise().minCoeff()).norm();
  const double same = 1e-12 * diag;  // this close to a vertex: that vertex
  // This close to the surface: inserted into it (handles picked on a surface and saved with a
  // few digits are a little off it).
  const double onSurface = 1e-5 * diag;
  double meanEdge = 0;
  for (int f = 0; f < S.F.rows(); ++f)
    for (int c = 0; c < 3; ++c)
      meanEdge += (S.V.row(S.F(f, c)) - S.V.row(S.F(f, (c + 1) % 3))).norm();
  meanEdge /= 3.0 * S.F.rows();

  // Candidate points: handle positions, then bone samples; `owner` names them in messages.
  for (int i = 0; i < H.P.rows(); ++i)
    if (!H.P.row(i).allFinite()) {
      error = "handle " + std::to_string(i) + " has a non-finite position";
      return false;
    }
  std::vector<Eigen::Vector3d> cand;
  std::vector<std::string> owner;
  for (int i = 0; i < H.P.rows(); ++i) {
    cand.push_back(H.P.row(i).transpose());
    owner.push_back("handle " + std::to_string(i) + " at " + pointText(cand.back()));
  }
  const double spacing = opt.boneSpacing > 0 ? opt.boneSpacing : meanEdge;
  std::vector<std::vector<int>> boneCand(H.B.rows());
  for (int b = 0; b < H.B.rows(); ++b) {
    int a = H.B(b, 0), c = H.B(b, 1);
    if (a < 0 || c < 0 || a >= H.P.rows() || c >= H.P.rows()) {
      error = "bone " + std::to_string(b) + " refers to handle position " +
              std::to_string(a < 0 || a >= H.P.rows() ? a : c) + ", but there are " +
              std::to_string(H.P.rows());
      return false;
    }
    Eigen::Vector3d p = H.P.row(a), q = H.P.row(c);
    int m = std::max(1, int(std::ceil((q - p).norm() / spacing)));
    boneCand[b].push_back(a);
    for (int k = 1; k < m; ++k) {
      cand.push_back(p + (q - p) * (double(k) / m));
      owner.push_back("bone " + std::to_string(b) + " (sample at " + pointText(cand.back()) + ")");
      boneCand[b].push_back(int(cand.size()) - 1);
    }
    boneCand[b].push_back(c);
  }

  // Place each candidate: an existing surface vertex, a point split into the surface, or an
  // interior TetGen input point. Equal candidates share one vertex.
  std::vector<Eigen::Vector3d> surfV;
  for (int i = 0; i < n; ++i) surfV.push_back(S.V.row(i).transpose());
  std::vector<std::array<int, 3>> surfF;
  for (int f = 0; f < S.F.rows(); ++f) surfF.push_back({S.F(f, 0), S.F(f, 1), S.F(f, 2)});
  std::vector<int> candVertex(cand.size(), -1);
  std::vector<int> kind(cand.size(), 1);  // 1 interior, 0 surface
  {
    Eigen::MatrixXd P(cand.size(), 3);
    for (size_t i = 0; i < cand.size(); ++i) P.row(i) = cand[i].transpose();
    std::vector<int> side = classifyPoints(S, P);
    std::vector<int> sideOriginal = simplified ? classifyPoints(original, P) : side;
    for (size_t i = 0; i < cand.size(); ++i) {
      for (int v = 0; v < n && candVertex[i] < 0; ++v)
        if ((surfV[v] - cand[i]).norm() <= same) candVertex[i] = v;
      if (candVertex[i] >= 0) continue;
      Eigen::Vector3d bary;
      double d = 0;
      const int nf = nearestFace(surfV, surfF, cand[i], bary, d);
      const double h = shortestEdge(surfV, surfF[nf]);
      // interior point; one much closer to the surface than the triangle there is wide joins
      // the surface instead (an interior vertex that close would make flat, sliver tets)
      if (side[i] > 0 && d > std::max(onSurface, 0.1 * h)) continue;
      double dOriginal = simplified ? surfaceDistance(original, cand[i]) : d;
      if (sideOriginal[i] < 0 && dOriginal > onSurface) {
        error = owner[i] + " lies outside the solid (distance " + std::to_string(dOriginal) +
                " from the surface)";
        return false;
      }
      if (d > onSurface && d > 0.5 * meanEdge) {
        error = owner[i] + " is " + std::to_string(d) +
                " outside the simplified surface: raise --max-faces";
        return false;
      }
      kind[i] = 0;  // on (or, after simplification, just outside) the surface
    }
  }
  std::vector<char> pinned(surfV.size(), 0);
  for (size_t i = 0; i < cand.size(); ++i)
    if (candVertex[i] >= 0) pinned[candVertex[i]] = 1;
  for (size_t i = 0; i < cand.size(); ++i) {
    if (candVertex[i] >= 0 || kind[i] != 0) continue;
    for (size_t j = 0; j < i; ++j)
      if (kind[j] == 0 && (cand[j] - cand[i]).norm() <= same) candVertex[i] = candVertex[j];
    if (candVertex[i] < 0) candVertex[i] = splitSurfaceAt(surfV, surfF, pinned, cand[i]);
  }
  const int nSurf = int(surfV.size());
  std::vector<Eigen::Vector3d> extra;
  for (size_t i = 0; i < cand.size(); ++i) {
    if (candVertex[i] >= 0) continue;
    for (size_t e = 0; e < extra.size() && candVertex[i] < 0; ++e)
      if ((extra[e] - cand[i]).norm() <= same) candVertex[i] = nSurf + int(e);
    if (candVertex[i] < 0) {
      extra.push_back(cand[i]);
      candVertex[i] = nSurf + int(extra.size()) - 1;
    }
  }
  int movedCorners = 0;
  for (int v = 0; v < n; ++v) movedCorners += surfV[v] != Eigen::Vector3d(S.V.row(v).transpose());
  if (nSurf > n || movedCorners > 0) {
    S.V.resize(nSurf, 3);
    for (int v = 0; v < nSurf; ++v) S.V.row(v) = surfV[v].transpose();
    S.F.resize(surfF.size(), 3);
    for (size_t f = 0; f < surfF.size(); ++f)
      for (int c = 0; c < 3; ++c) S.F(f, c) = surfF[f][c];
    if (nSurf > n)
      notes.push_back(std::to_string(nSurf - n) +
                      " handle point(s) on the surface inserted into its triangles");
    if (movedCorners > 0)
      notes.push_back(std::to_string(movedCorners) +
                      " surface vertex(es) moved onto nearby handle points");
  }
  if ((nSurf > n || movedCorners > 0) && !checkNoSelfIntersection(S, error)) {
    error = "after inserting handle points into the surface: " + error;
    return false;
  }
  hv.vertex.resize(H.P.rows());
  hv.distance = Eigen::VectorXd::Zero(H.P.rows());
  for (int i = 0; i < H.P.rows(); ++i) hv.vertex(i) = candVertex[i];
  hv.bone.assign(H.B.rows(), {});
  for (int b = 0; b < H.B.rows(); ++b)
    for (int c : boneCand[b]) hv.bone[b].push_back(candVertex[c]);

  tetgenio in;
  in.firstnumber = 0;
  in.numberofpoints = nSurf + int(extra.size());
  in.pointlist = new REAL[size_t(in.numberofpoints) * 3];
  for (int i = 0; i < nSurf; ++i)
    for (int c = 0; c < 3; ++c) in.pointlist[3 * i + c] = S.V(i, c);
  for (size_t e = 0; e < extra.size(); ++e)
    for (int c = 0; c < 3; ++c) in.pointlist[3 * (nSurf + e) + c] = extra[e](c);
  in.numberoffacets = int(S.F.rows());
  in.facetlist = new tetgenio::facet[in.numberoffacets];
  for (int f = 0; f < in.numberoffacets; ++f) {
    tetgenio::facet& fa = in.facetlist[f];
    tetgenio::init(&fa);
    fa.numberofpolygons = 1;
    fa.polygonlist = new tetgenio::polygon[1];
    tetgenio::init(&fa.polygonlist[0]);
    fa.polygonlist[0].numberofvertices = 3;
    fa.polygonlist[0].vertexlist = new int[3];
    for (int c = 0; c < 3; ++c) fa.polygonlist[0].vertexlist[c] = S.F(f, c);
  }

  std::string sw = opt.switches;
  if (!sw.empty() && sw[0] == '-') sw.erase(0, 1);
  for (char c : sw)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '/' && c != ',' &&
        c != '-' && c != 'e' && c != '+') {
      error = "bad TetGen switches '" + opt.switches + "'";
      return false;
    }
  if (sw.find('Q') == std::string::npos) sw += 'Q';
  if (sw.find('z') == std::string::npos) sw += 'z';
  std::vector<char> swBuf(sw.begin(), sw.end());
  swBuf.push_back('\0');
  TetgenResult res;
  if (!runTetgen(swBuf.data(), in, res, error)) {
    error += " (switches '" + sw + "')";
    return false;
  }
  const long long np = (long long)res.points.size() / 3, nt = (long long)res.tets.size() / 4;
  if (nt <= 0) {
    error = "TetGen produced no tetrahedra (switches '" + sw + "')";
    return false;
  }
  if (np < in.numberofpoints) {
    error = "TetGen dropped input points (" + std::to_string(in.numberofpoints) + " in, " +
            std::to_string(np) + " out; switches '" + sw + "')";
    return false;
  }
  for (int i = 0; i < in.numberofpoints; ++i)
    for (int c = 0; c < 3; ++c)
      if (res.points[3 * i + c] != in.pointlist[3 * i + c]) {
        error = "TetGen renumbered the input vertices (row " + std::to_string(i) +
                " moved; switches '" + sw + "'): the surface vertices must come first";
        return false;
      }
  M.V.resize(np, 3);
  for (long long i = 0; i < np; ++i)
    for (int c = 0; c < 3; ++c) M.V(i, c) = res.points[3 * i + c];
  M.T.resize(nt, 4);
  for (long long t = 0; t < nt; ++t)
    for (int c = 0; c < 4; ++c) M.T(t, c) = res.tets[4 * t + c];
  if (M.T.minCoeff() < 0 || M.T.maxCoeff() >= M.V.rows()) {
    error = "TetGen returned out-of-range tetrahedron indices";
    return false;
  }
  // Positive orientation, whatever TetGen's convention.
  Eigen::VectorXd v = tetVolumes(M);
  for (int t = 0; t < M.T.rows(); ++t)
    if (v(t) < 0) std::swap(M.T(t, 2), M.T(t, 3));
  // An inserted point no tet uses was outside the solid (TetGen discards those silently).
  std::vector<char> used(M.V.rows(), 0);
  for (int t = 0; t < M.T.rows(); ++t)
    for (int c = 0; c < 4; ++c) used[M.T(t, c)] = 1;
  for (int i = 0; i < H.P.rows(); ++i)
    if (!used[hv.vertex(i)]) {
      error = "handle " + std::to_string(i) + " at " + pointText(H.P.row(i).transpose()) +
              " lies outside the solid";
      return false;
    }
  for (int b = 0; b < H.B.rows(); ++b)
    for (int k : hv.bone[b])
      if (!used[k]) {
        error = "bone " + std::to_string(b) + " leaves the solid near " +
                pointText(M.V.row(k).transpose());
        return false;
      }
  surfaceVertexCount = n;
  return true;
}

HandleVertices snapHandles(const TetMesh& M, const HandleGeometry& H, double boneTolerance) {
  HandleVertices hv;
  hv.vertex.resize(H.P.rows());
  hv.distance.resize(H.P.rows());
  for (int i = 0; i < H.P.rows(); ++i) {
    double best = std::numeric_limits<double>::infinity();
    int arg = -1;
    for (int v = 0; v < M.V.rows(); ++v) {
      double d = (M.V.row(v) - H.P.row(i)).squaredNorm();
      if (d < best) best = d, arg = v;
    }
    hv.vertex(i) = arg;
    hv.distance(i) = std::sqrt(best);
  }
  hv.bone.assign(H.B.rows(), {});
  for (int b = 0; b < H.B.rows(); ++b) {
    if (H.B(b, 0) < 0 || H.B(b, 1) < 0 || H.B(b, 0) >= H.P.rows() || H.B(b, 1) >= H.P.rows())
      continue;
    Eigen::RowVector3d p = H.P.row(H.B(b, 0)), q = H.P.row(H.B(b, 1)), d = q - p;
    double len2 = d.squaredNorm();
    std::vector<std::pair<double, int>> on;
    for (int v = 0; v < M.V.rows(); ++v) {
      double t = len2 > 0 ? std::clamp((M.V.row(v) - p).dot(d) / len2, 0.0, 1.0) : 0.0;
      if ((M.V.row(v) - (p + t * d)).norm() <= boneTolerance) on.push_back({t, v});
    }
    std::sort(on.begin(), on.end());
    for (auto& e : on) hv.bone[b].push_back(e.second);
  }
  return hv;
}

}  // namespace deform
