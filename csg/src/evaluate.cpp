// The geometry evaluator: walks the CSG node tree bottom-up, memoizing identical subtrees,
// and produces OpenSCAD 2021.01's geometry. 3D primitives stay as polygon soups (PolyMesh)
// until a boolean needs an exact solid, so transforms of primitives are plain double math
// (as in OpenSCAD) and unions of bbox-disjoint parts are concatenations, not Nef operations.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <unordered_map>

#include "hull_minkowski.h"
#include "mesh_io.h"
#include "tessellate.h"
#include "twod.h"

namespace csg {

class Evaluator {
 public:
  explicit Evaluator(Warn w) : warn(std::move(w)), backend(makeNefBackend()) {}
  Warn warn;
  std::unique_ptr<Backend> backend;
  std::unordered_map<const scad::Node*, std::string> keys;
  std::unordered_map<std::string, Geometry> cache;
  std::string baseDirectory;
  bool failed = false;  // an ERROR that makes the render fail (exit 1)
  std::string error;
  /// How often each subtree (by key) occurs in the whole tree; filled by render().
  std::unordered_map<std::string, int> useCount;
  /// Memo of pure3D().
  std::unordered_map<const scad::Node*, bool> pure;
  /// Memo of safeToPush() (a multmatrix node's own matrix).
  std::unordered_map<const scad::Node*, bool> safe;

  const std::string& key(const scad::Node& n);
};

namespace {

void appendParam(const scad::Param& p, std::string* out) {
  switch (p.kind) {
    case scad::Param::Kind::Undef:
      *out += "u";
      break;
    case scad::Param::Kind::Bool:
      *out += p.boolean ? "t" : "f";
      break;
    case scad::Param::Kind::Number: {
      char buf[32];
      snprintf(buf, sizeof buf, "%.17g", p.number);
      *out += buf;
      break;
    }
    case scad::Param::Kind::String:
      *out += '"';
      *out += p.text;
      *out += '"';
      break;
    case scad::Param::Kind::List:
      *out += '[';
      for (const auto& q : p.list) {
        appendParam(q, out);
        *out += ',';
      }
      *out += ']';
      break;
  }
}

}  // namespace

// The cache key is the subtree's full text (name, exact parameters, children), the same
// identity openscad's dumped-subtree cache uses. import() also keys on the file.
const std::string& Evaluator::key(const scad::Node& n) {
  auto it = keys.find(&n);
  if (it != keys.end()) return it->second;
  std::string k = n.name;
  if (n.isBackground) k += '%';
  k += '(';
  for (const auto& kv : n.params) {
    k += kv.first;
    k += '=';
    appendParam(kv.second, &k);
    k += ',';
  }
  if (n.name == "import" && n.loc.file) k += "@" + *n.loc.file;
  k += "){";
  for (const auto& c : n.children) {
    if (c) k += key(*c);
    k += ';';
  }
  k += '}';
  return keys.emplace(&n, std::move(k)).first->second;
}

const Warn& warner(Evaluator& ev) { return ev.warn; }
Backend& backend(Evaluator& ev) { return *ev.backend; }

PolyMesh meshOf(Evaluator& ev, const Geometry& g) {
  if (g.kind == Geometry::Kind::Mesh3D) return *g.mesh;
  if (g.kind == Geometry::Kind::Solid3D) return ev.backend->toMesh(g.solid);
  return {};
}

namespace {

BBox3 bboxOf(Evaluator& ev, const Geometry& g) {
  if (g.kind == Geometry::Kind::Mesh3D) return bboxOf(*g.mesh);
  if (g.kind == Geometry::Kind::Solid3D) return ev.backend->bbox(g.solid);
  return {};
}

size_t facetsOf(Evaluator& ev, const Geometry& g) {
  if (g.kind == Geometry::Kind::Mesh3D) return g.mesh->faces.size();
  if (g.kind == Geometry::Kind::Solid3D) return ev.backend->facetCount(g.solid);
  return 0;
}

/// The exact solid of a 3D geometry; null when there is none (an ERROR when a mesh cannot
/// become one), and then the render fails (ev.failed).
SolidPtr solidOf(Evaluator& ev, const Geometry& g) {
  if (g.kind == Geometry::Kind::Solid3D) return g.solid;
  SolidPtr s;
  if (g.kind == Geometry::Kind::Mesh3D) {
    std::string why;
    s = ev.backend->fromMesh(*g.mesh, &why);
    if (!s) ev.warn("ERROR: CGAL error in CGALUtils::createNefPolyhedronFromGeometry(): " + why);
  }
  if (!s) ev.failed = true;
  return s;
}

Geometry fromSolid(Evaluator& ev, SolidPtr s) {
  if (!s || ev.backend->isEmpty(s)) return Geometry::empty();
  return Geometry::of(std::move(s));
}

}  // namespace

namespace {

/// One operand of an n-ary union: a geometry and the transforms still to be applied to it,
/// outermost first (so the last one is applied first). Transforms are applied one by one (as
/// openscad applies each multmatrix in turn), so points that coincide after the inner ones still
/// coincide after the outer ones.
struct Part {
  Geometry g;
  std::vector<Mat4> chain;
};

bool isTranslation(const Mat4& m) {
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      if (m[i][j] != (i == j ? 1.0 : 0.0)) return false;
    }
  }
  return true;
}

/// `g` transformed by `m`: a polygon soup in doubles, an exact solid exactly.
Geometry transform3D(Evaluator& ev, const Geometry& g, const Mat4& m) {
  if (g.kind == Geometry::Kind::Solid3D) {
    if (determinant3(m) == 0) {
      // A degenerate matrix flattens the solid; openscad exports no facets for it.
      return Geometry::of(PolyMesh{});
    }
    // Exact, as openscad: rounding the boundary to doubles here and rebuilding the solid
    // later was tried and breaks closedness (slivers) in nested rotated unions.
    return fromSolid(ev, ev.backend->transform(g.solid, m));
  }
  PolyMesh out;
  out.convex = g.mesh->convex;
  bool flip = determinant3(m) < 0;
  out.faces.reserve(g.mesh->faces.size());
  for (const auto& f : g.mesh->faces) {
    std::vector<Vec3> poly;
    poly.reserve(f.size());
    for (const auto& p : f) poly.push_back(csg::apply(m, p));
    if (flip) std::reverse(poly.begin(), poly.end());
    out.faces.push_back(std::move(poly));
  }
  return Geometry::of(std::move(out));
}

/// `b` widened on each axis by a relative 1e-9 of its coordinates (far above the rounding of
/// transformed doubles) plus `extra`.
BBox3 widened(BBox3 b, double extra) {
  for (int k = 0; k < 3; ++k) {
    double slack = 1e-9 * (std::fabs(b.min[k]) + std::fabs(b.max[k]) + 1) + extra;
    b.min[k] -= slack;
    b.max[k] += slack;
  }
  return b;
}

/// World bounds of a part: the box corners through each transform in turn (a conservative
/// box), widened by a relative 1e-9 and by kGridGap, so neither rounding nor the grid the
/// Nef backend puts vertices on can make touching parts look disjoint.
BBox3 partBox(Evaluator& ev, const Part& p) {
  BBox3 b = bboxOf(ev, p.g);
  if (b.empty) return b;
  for (auto it = p.chain.rbegin(); it != p.chain.rend(); ++it) {
    const Mat4& m = *it;
    BBox3 t;
    for (int c = 0; c < 8; ++c) {
      Vec3 q{(c & 1) ? b.max[0] : b.min[0], (c & 2) ? b.max[1] : b.min[1],
             (c & 4) ? b.max[2] : b.min[2]};
      t.add(csg::apply(m, q));
    }
    b = t;
  }
  return widened(b, kGridGap);
}

/// The part with its transforms applied, innermost first (transform3D).
Geometry materialize(Evaluator& ev, const Part& p) {
  Geometry g = p.g;
  for (auto it = p.chain.rbegin(); it != p.chain.rend() && !g.isEmpty(); ++it) {
    g = transform3D(ev, g, *it);
  }
  return g;
}

/// True when a plane with a clear gap separates two polygon soups: the candidate directions
/// are the faces' normals; the gap must exceed 1e-9 of the coordinates' magnitude (far above
/// the rounding of the dot products) plus twice kGridGap (the Nef backend's grid), so
/// "separated" soups share no point and their concatenation is exactly their union. (A
/// sufficient test; big pairs are not tried.)
bool separated(const PolyMesh& a, const PolyMesh& b) {
  size_t va = 0, vb = 0;
  for (const auto& f : a.faces) va += f.size();
  for (const auto& f : b.faces) vb += f.size();
  if ((a.faces.size() + b.faces.size()) * (va + vb) > 4000000) return false;
  double scale = 0;
  for (const PolyMesh* m : {&a, &b}) {
    for (const auto& f : m->faces) {
      for (const auto& p : f) {
        scale = std::max({scale, std::fabs(p[0]), std::fabs(p[1]), std::fabs(p[2])});
      }
    }
  }
  auto range = [](const PolyMesh& m, const Vec3& n, double* lo, double* hi) {
    *lo = INFINITY;
    *hi = -INFINITY;
    for (const auto& f : m.faces) {
      for (const auto& p : f) {
        double d = n[0] * p[0] + n[1] * p[1] + n[2] * p[2];
        *lo = std::min(*lo, d);
        *hi = std::max(*hi, d);
      }
    }
  };
  for (const PolyMesh* m : {&a, &b}) {
    for (const auto& f : m->faces) {
      Vec3 n = newellNormal(f);
      double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
      if (!(len > 0)) continue;
      for (double& c : n) c /= len;
      double alo, ahi, blo, bhi;
      range(a, n, &alo, &ahi);
      range(b, n, &blo, &bhi);
      double gap = 1e-9 * (scale + 1) + 2 * kGridGap;
      if (blo > ahi + gap || alo > bhi + gap) return true;
    }
  }
  return false;
}

/// Whether two geometries with boxes `ba`, `bb` may share a point.
bool mayTouch(const Geometry& a, const Geometry& b, const BBox3& ba, const BBox3& bb) {
  if (!ba.overlaps(bb)) return false;
  if (a.kind == Geometry::Kind::Mesh3D && b.kind == Geometry::Kind::Mesh3D)
    return !separated(*a.mesh, *b.mesh);
  return true;
}

/// Splits `geos` (with their boxes) into groups that need no exact operation among
/// themselves: polygon soups whose (widened) boxes are pairwise disjoint are concatenated into
/// one soup, which is exactly their union; exact solids stay alone. Greedy, largest first.
std::vector<Geometry> disjointGroups(Evaluator& ev, const std::vector<Geometry>& geos,
                                     const std::vector<BBox3>& boxes) {
  std::vector<size_t> items(geos.size());
  for (size_t i = 0; i < items.size(); ++i) items[i] = i;
  std::stable_sort(items.begin(), items.end(), [&](size_t a, size_t b) {
    return facetsOf(ev, geos[a]) > facetsOf(ev, geos[b]);
  });
  std::vector<std::vector<size_t>> groups;
  std::vector<Geometry> out;
  for (size_t i : items) {
    if (geos[i].kind != Geometry::Kind::Mesh3D) {
      out.push_back(geos[i]);
      continue;
    }
    bool placed = false;
    for (auto& grp : groups) {
      bool clash = false;
      for (size_t j : grp) {
        if (mayTouch(geos[i], geos[j], boxes[i], boxes[j])) {
          clash = true;
          break;
        }
      }
      if (!clash) {
        grp.push_back(i);
        placed = true;
        break;
      }
    }
    if (!placed) groups.push_back({i});
  }
  for (const auto& grp : groups) {
    if (grp.size() == 1) {
      out.push_back(geos[grp[0]]);
      continue;
    }
    PolyMesh cat;
    for (size_t j : grp) {
      const auto& f = geos[j].mesh->faces;
      cat.faces.insert(cat.faces.end(), f.begin(), f.end());
    }
    out.push_back(Geometry::of(std::move(cat)));
  }
  return out;
}

/// Exact union of geometries whose boxes overlap (a connected cluster): disjoint soups are
/// first concatenated (disjointGroups), the groups then go through the backend smallest
/// first, as OpenSCAD 2021.01 orders its unions.
Geometry unionCluster(Evaluator& ev, const std::vector<Geometry>& geos,
                      const std::vector<BBox3>& boxes) {
  if (geos.size() == 1) return geos[0];
  std::vector<Geometry> groups = disjointGroups(ev, geos, boxes);
  if (groups.size() == 1) return groups[0];
  using Item = std::pair<size_t, SolidPtr>;
  auto cmp = [](const Item& a, const Item& b) { return a.first > b.first; };
  std::vector<Item> heap;
  for (const auto& g : groups) {
    SolidPtr s = solidOf(ev, g);
    if (!s) return Geometry::empty();
    heap.emplace_back(facetsOf(ev, g), s);
  }
  std::make_heap(heap.begin(), heap.end(), cmp);
  while (heap.size() > 1) {
    std::pop_heap(heap.begin(), heap.end(), cmp);
    Item a = heap.back();
    heap.pop_back();
    std::pop_heap(heap.begin(), heap.end(), cmp);
    Item b = heap.back();
    heap.pop_back();
    SolidPtr u = ev.backend->apply(BoolOp::Union, a.second, b.second);
    heap.emplace_back(ev.backend->facetCount(u), u);
    std::push_heap(heap.begin(), heap.end(), cmp);
  }
  return fromSolid(ev, heap[0].second);
}

/// Triangles of a part in world coordinates, appended to `out` (the final result only: no
/// boolean follows, so the transforms are applied to the exported doubles).
void appendTriangles(Evaluator& ev, const Part& p, Mesh* out) {
  Mesh m;
  std::vector<Vec3> verts;
  if (p.g.kind == Geometry::Kind::Mesh3D) {
    polyMeshToMesh(*p.g.mesh, &m);
  } else if (p.g.kind == Geometry::Kind::Solid3D) {
    ev.backend->toTriangles(p.g.solid, &m.vertices, &m.triangles);
  } else {
    return;
  }
  bool flip = false;
  for (auto it = p.chain.rbegin(); it != p.chain.rend(); ++it) {
    const Mat4& t = *it;
    for (auto& v : m.vertices) v = csg::apply(t, v);
    if (determinant3(t) < 0) flip = !flip;
  }
  int base = static_cast<int>(out->vertices.size());
  out->vertices.insert(out->vertices.end(), m.vertices.begin(), m.vertices.end());
  for (auto t : m.triangles) {
    if (flip) std::swap(t[1], t[2]);
    out->triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
  }
}

/// The union of `input`. Parts are clustered by box overlap (touching counts): only parts
/// inside a cluster need an exact union. With `finalMesh` given (the top level: nothing but
/// export follows) each cluster's triangles go straight into it, transformed in doubles, and
/// `any` tells whether there was a 3D part; otherwise clusters of soups are concatenated and
/// exact ones joined pairwise.
Geometry joinParts(Evaluator& ev, const std::vector<Part>& input, Mesh* finalMesh = nullptr,
                   bool* any = nullptr) {
  const bool final = finalMesh != nullptr;
  std::vector<Part> parts;
  for (const auto& p : input) {
    if (p.g.is3D()) parts.push_back(p);
  }
  if (any) *any = !parts.empty();
  if (parts.empty()) return Geometry::empty();
  if (parts.size() == 1 && !final) return materialize(ev, parts[0]);
  size_t n = parts.size();
  // Soups are moved into place now (cheap, in doubles); exact solids only when they must.
  for (auto& p : parts) {
    if (p.g.kind == Geometry::Kind::Mesh3D && !p.chain.empty()) p = Part{materialize(ev, p), {}};
  }
  std::vector<BBox3> boxes(n);
  for (size_t i = 0; i < n; ++i) boxes[i] = partBox(ev, parts[i]);
  std::vector<size_t> parent(n);
  for (size_t i = 0; i < n; ++i) parent[i] = i;
  auto find = [&](size_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (size_t i = 0; i < n; ++i) {
    for (size_t j = i + 1; j < n; ++j) {
      if (find(i) != find(j) && mayTouch(parts[i].g, parts[j].g, boxes[i], boxes[j]))
        parent[find(i)] = find(j);
    }
  }
  std::map<size_t, std::vector<size_t>> clusters;
  for (size_t i = 0; i < n; ++i) clusters[find(i)].push_back(i);
  std::vector<Geometry> merged;
  for (auto& kv : clusters) {
    if (final && kv.second.size() == 1) {
      appendTriangles(ev, parts[kv.second[0]], finalMesh);
      continue;
    }
    std::vector<Geometry> geos;
    std::vector<BBox3> gboxes;
    for (size_t i : kv.second) {
      geos.push_back(materialize(ev, parts[i]));
      gboxes.push_back(boxes[i]);
    }
    Geometry u = unionCluster(ev, geos, gboxes);
    if (ev.failed) return Geometry::empty();
    if (final) {
      appendTriangles(ev, Part{u, {}}, finalMesh);
    } else if (!u.isEmpty()) {
      merged.push_back(u);
    }
  }
  if (final || merged.empty()) return Geometry::empty();
  if (merged.size() == 1) return merged[0];
  bool allMeshes = std::all_of(merged.begin(), merged.end(),
                               [](const Geometry& g) { return g.kind == Geometry::Kind::Mesh3D; });
  if (allMeshes) {
    PolyMesh cat;
    for (const auto& g : merged) {
      cat.faces.insert(cat.faces.end(), g.mesh->faces.begin(), g.mesh->faces.end());
    }
    return Geometry::of(std::move(cat));
  }
  // Disjoint groups, some exact: join them exactly but pairwise (a balanced tree), so no
  // single operand grows with every step. (Concatenating their rounded boundaries would be
  // cheaper, but a later boolean on that rounded soup can fail to be closed.)
  std::vector<SolidPtr> level;
  for (const auto& g : merged) {
    SolidPtr s = solidOf(ev, g);
    if (!s) return Geometry::empty();
    level.push_back(s);
  }
  while (level.size() > 1) {
    std::vector<SolidPtr> up;
    for (size_t i = 0; i + 1 < level.size(); i += 2) {
      up.push_back(ev.backend->apply(BoolOp::Union, level[i], level[i + 1]));
    }
    if (level.size() % 2) up.push_back(level.back());
    level.swap(up);
  }
  return fromSolid(ev, level[0]);
}

}  // namespace

Geometry unionAll(Evaluator& ev, const std::vector<Geometry>& input) {
  std::vector<Part> parts;
  for (const auto& g : input) parts.push_back(Part{g, {}});
  return joinParts(ev, parts);
}

namespace {

Geometry difference3D(Evaluator& ev, const std::vector<Geometry>& parts) {
  if (parts.empty() || !parts[0].is3D()) return Geometry::empty();
  Geometry first = parts[0];
  BBox3 box = bboxOf(ev, first);
  std::vector<Geometry> cutters;
  for (size_t i = 1; i < parts.size(); ++i) {
    if (parts[i].is3D() && bboxOf(ev, parts[i]).overlaps(box)) cutters.push_back(parts[i]);
  }
  if (cutters.empty()) return first;
  SolidPtr acc = solidOf(ev, first);
  if (!acc) return Geometry::empty();
  // A - B1 - B2 = A - (B1 u B2): cutters whose boxes are pairwise disjoint are subtracted in
  // one step (their soups concatenated), so the minuend is rebuilt once per group.
  std::vector<BBox3> boxes;
  for (const auto& c : cutters) boxes.push_back(partBox(ev, Part{c, {}}));
  for (const auto& c : disjointGroups(ev, cutters, boxes)) {
    SolidPtr s = solidOf(ev, c);
    if (!s) return Geometry::empty();
    acc = ev.backend->apply(BoolOp::Difference, acc, s);
  }
  return fromSolid(ev, acc);
}

Geometry intersection3D(Evaluator& ev, const std::vector<Geometry>& parts) {
  std::vector<Geometry> ops;
  for (const auto& g : parts) {
    if (g.isEmpty()) return Geometry::empty();  // intersection with nothing is nothing
    if (g.is3D()) ops.push_back(g);
  }
  if (ops.empty()) return Geometry::empty();
  if (ops.size() == 1) return ops[0];
  BBox3 common = bboxOf(ev, ops[0]);
  for (size_t i = 1; i < ops.size(); ++i) {
    BBox3 b = bboxOf(ev, ops[i]);
    if (!common.overlaps(b)) return Geometry::empty();
    for (int k = 0; k < 3; ++k) {
      common.min[k] = std::max(common.min[k], b.min[k]);
      common.max[k] = std::min(common.max[k], b.max[k]);
    }
  }
  SolidPtr acc = solidOf(ev, ops[0]);
  for (size_t i = 1; acc && i < ops.size(); ++i) {
    SolidPtr s = solidOf(ev, ops[i]);
    acc = s ? ev.backend->apply(BoolOp::Intersection, acc, s) : nullptr;
  }
  return fromSolid(ev, acc);
}

/// Chooses the dimension of an operation on `children` and drops children of the other one
/// with openscad's two warnings (on the offending child's line).
std::vector<Geometry> sameDimension(Evaluator& ev, const scad::Node& node,
                                    const std::vector<Geometry>& kids, int* dim) {
  *dim = 0;
  bool mixed = false;
  std::vector<Geometry> out;
  for (size_t i = 0; i < kids.size(); ++i) {
    const Geometry& g = kids[i];
    if (g.isEmpty()) {
      out.push_back(g);
      continue;
    }
    int d = g.is2D() ? 2 : 3;
    if (*dim == 0) *dim = d;
    if (d != *dim) {
      std::string where = i < node.children.size() && node.children[i]
                              ? locationSuffix(*node.children[i])
                              : locationSuffix(node);
      if (!mixed) ev.warn("WARNING: Mixing 2D and 3D objects is not supported" + where);
      mixed = true;
      ev.warn(std::string("WARNING: Ignoring ") + (d == 2 ? "2D" : "3D") + " child object for " +
              (*dim == 2 ? "2D" : "3D") + " operation" + where);
      continue;
    }
    out.push_back(g);
  }
  return out;
}

Geometry resize3D(Evaluator& ev, const scad::Node& node, const Geometry& g) {
  if (g.is2D()) return resize2D(node, g);  // the 2D half's rule (twod.h)
  BBox3 b = bboxOf(ev, g);
  if (b.empty) return g;
  Vec3 newsize{0, 0, 0};
  bool autos[3] = {false, false, false};
  if (const scad::Param* p = node.param("newsize")) {
    if (p->kind == scad::Param::Kind::List) {
      for (size_t i = 0; i < 3 && i < p->list.size(); ++i) {
        if (p->list[i].kind == scad::Param::Kind::Number) newsize[i] = p->list[i].number;
      }
    } else if (p->kind == scad::Param::Kind::Number) {
      newsize = {p->number, p->number, p->number};
    }
  }
  if (const scad::Param* p = node.param("auto")) {
    if (p->kind == scad::Param::Kind::List) {
      for (size_t i = 0; i < 3 && i < p->list.size(); ++i) {
        const auto& q = p->list[i];
        autos[i] = (q.kind == scad::Param::Kind::Bool && q.boolean) ||
                   (q.kind == scad::Param::Kind::Number && q.number != 0);
      }
    } else if (p->kind == scad::Param::Kind::Bool) {
      autos[0] = autos[1] = autos[2] = p->boolean;
    }
  }
  Vec3 scale{1, 1, 1};
  double autoscale = 0;
  for (int i = 0; i < 3; ++i) {
    double size = b.max[i] - b.min[i];
    if (newsize[i] > 0 && size > 0) {
      scale[i] = newsize[i] / size;
      autoscale = std::max(autoscale, scale[i]);
    }
  }
  for (int i = 0; i < 3; ++i) {
    if (newsize[i] <= 0 && autos[i] && autoscale > 0) scale[i] = autoscale;
  }
  Mat4 m = identity4();
  for (int i = 0; i < 3; ++i) m[i][i] = scale[i];
  return transform3D(ev, g, m);
}

Geometry import3D(Evaluator& ev, const scad::Node& node) {
  const scad::Param* fp = node.param("file");
  std::string file = fp && fp->kind == scad::Param::Kind::String ? fp->text : "";
  std::string lower = file;
  for (auto& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  auto ends = [&](const char* ext) {
    size_t n = strlen(ext);
    return lower.size() >= n && lower.compare(lower.size() - n, n, ext) == 0;
  };
  if (!ends(".stl") && !ends(".off")) {
    if (is2DNodeName("import")) return evaluate2D(ev, node);  // dxf/svg: the 2D half
    return Geometry::empty();
  }
  std::string path = resolvePath(ev, node, file);
  PolyMesh pm;
  std::string err;
  if (!readPolyMesh(path, file, &pm, &err)) {
    // openscad words this one warning with " at line N" rather than the usual suffix.
    bool cantOpen = err.rfind("Can't open", 0) == 0;
    ev.warn("WARNING: " + err +
            (cantOpen ? " at line " + std::to_string(node.loc.firstLine) : locationSuffix(node)));
    return Geometry::empty();
  }
  if (paramBool(node, "center", false)) {
    BBox3 b = bboxOf(pm);
    Mat4 m = identity4();
    for (int i = 0; i < 3; ++i) m[i][3] = -(b.min[i] + b.max[i]) / 2;
    return transform3D(ev, Geometry::of(std::move(pm)), m);
  }
  return Geometry::of(std::move(pm));
}

// ----- transforms pushed down to the primitives -------------------------------------
//
// Exact solids carry their coordinates as rationals; every exact rotation of a solid makes
// them longer (products of 53-bit mantissas), and every later boolean pays for it in GCDs.
// In a subtree made of 3D operations only, multmatrix transforms are therefore not applied
// to the evaluated solid but pushed down to the primitives' double vertices (one matrix after
// the other, as openscad transforms its polygon soups), and unions are flattened into one
// n-ary union of parts. The exception keeps the subtree cache useful: a subtree that occurs
// more than once under a pure translation is evaluated once and moved as a whole.

bool unionLike(const std::string& name) {
  return name == "group" || name == "union" || name == "color" || name == "render" ||
         name == "root";
}

/// True when every node of the subtree is a 3D operation or primitive (so no child can be
/// 2D and no mixing warning can arise) — the subtrees where transforms may be pushed down.
bool pure3D(Evaluator& ev, const scad::Node& node) {
  auto it = ev.pure.find(&node);
  if (it != ev.pure.end()) return it->second;
  bool ok;
  const std::string& n = node.name;
  if (node.isBackground || n == "cube" || n == "sphere" || n == "cylinder" || n == "polyhedron" ||
      n == "linear_extrude" || n == "rotate_extrude") {
    ok = true;
  } else if (unionLike(n) || n == "multmatrix" || n == "difference" || n == "intersection" ||
             n == "hull" || n == "minkowski" || n == "resize") {
    ok = true;
    for (const auto& c : node.children) {
      if (c && !pure3D(ev, *c)) {
        ok = false;
        break;
      }
    }
  } else {
    ok = false;
  }
  ev.pure[&node] = ok;
  return ok;
}

bool reused(Evaluator& ev, const scad::Node& node) {
  auto it = ev.useCount.find(ev.key(node));
  return it != ev.useCount.end() && it->second > 1;
}

/// A multmatrix whose matrix can be pushed down: well formed, finite, invertible.
bool pushableMatrix(const scad::Node& node, Mat4* m) {
  if (node.name != "multmatrix" || !matrixOf(node, m)) return false;
  for (const auto& row : *m) {
    for (double x : row) {
      if (!std::isfinite(x)) return false;
    }
  }
  return determinant3(*m) != 0;
}

Geometry evaluatePushed(Evaluator& ev, const scad::Node& node, const std::vector<Mat4>& chain);

/// True when two soups have faces in (nearly) one plane whose boxes meet: a contact that is
/// exact in the local frame and only approximately so once a rotation has been applied to the
/// doubles (the exact union would then keep slivers). Big pairs count as a contact.
bool nearCoplanarContact(const PolyMesh& a, const PolyMesh& b) {
  if (a.faces.size() * b.faces.size() > 1000000) return true;
  struct Plane {
    Vec3 n;
    double d;
    BBox3 box;
  };
  auto planes = [](const PolyMesh& m, double* scale) {
    std::vector<Plane> out;
    for (const auto& f : m.faces) {
      Plane p{newellNormal(f), 0, {}};
      for (const Vec3& u : f) {
        p.box.add(u);
        *scale = std::max({*scale, std::fabs(u[0]), std::fabs(u[1]), std::fabs(u[2])});
      }
      double len = std::sqrt(p.n[0] * p.n[0] + p.n[1] * p.n[1] + p.n[2] * p.n[2]);
      if (!(len > 0)) continue;
      for (double& c : p.n) c /= len;
      p.d = p.n[0] * f[0][0] + p.n[1] * f[0][1] + p.n[2] * f[0][2];
      out.push_back(p);
    }
    return out;
  };
  double scale = 0;
  std::vector<Plane> pa = planes(a, &scale), pb = planes(b, &scale);
  const double tol = 1e-9 * (scale + 1);
  for (const Plane& x : pa) {
    BBox3 bx = x.box;
    for (int k = 0; k < 3; ++k) bx.min[k] -= tol, bx.max[k] += tol;
    for (const Plane& y : pb) {
      double dot = x.n[0] * y.n[0] + x.n[1] * y.n[1] + x.n[2] * y.n[2];
      if (std::fabs(dot) < 1 - 1e-9) continue;
      if (std::fabs(x.d - (dot > 0 ? y.d : -y.d)) > tol) continue;
      if (bx.overlaps(y.box)) return true;
    }
  }
  return false;
}

/// The primitives' soups of a pure3D subtree under `chain` (what pushing the chain down would
/// transform); false when something else than a soup is met.
bool pushedLeaves(Evaluator& ev, const scad::Node& node, const std::vector<Mat4>& chain,
                  std::vector<PolyMesh>* out) {
  if (node.isBackground) return true;
  const std::string& n = node.name;
  Mat4 m;
  bool matrix = pushableMatrix(node, &m);
  if (unionLike(n) || matrix || n == "difference" || n == "intersection" || n == "hull") {
    std::vector<Mat4> inner = chain;
    if (matrix) inner.push_back(m);
    for (const auto& c : node.children) {
      if (c && !pushedLeaves(ev, *c, inner, out)) return false;
    }
    return true;
  }
  Geometry g = evaluateNode(ev, node);
  if (g.isEmpty()) return true;
  if (g.kind != Geometry::Kind::Mesh3D) return false;
  Geometry t = materialize(ev, Part{g, chain});
  out->push_back(*t.mesh);
  return true;
}

/// Whether a rotation (or any non-translation) `m` may be pushed down into `node`'s children:
/// only when no two of the primitives below touch along a shared plane (see
/// nearCoplanarContact); otherwise the subtree is evaluated in its own frame and the exact
/// solid is transformed, as openscad does.
bool safeToPush(Evaluator& ev, const scad::Node& node, const Mat4& m) {
  std::vector<PolyMesh> leaves;
  std::vector<Mat4> chain{m};
  for (const auto& c : node.children) {
    if (c && !pushedLeaves(ev, *c, chain, &leaves)) return false;
  }
  std::vector<BBox3> boxes;
  for (const auto& l : leaves) {
    boxes.push_back(widened(bboxOf(l), 0));
  }
  for (size_t i = 0; i < leaves.size(); ++i) {
    for (size_t j = i + 1; j < leaves.size(); ++j) {
      if (boxes[i].overlaps(boxes[j]) && nearCoplanarContact(leaves[i], leaves[j])) return false;
    }
  }
  return true;
}

/// A multmatrix whose matrix `m` is pushed down into its children: a pushableMatrix that is a
/// translation or safeToPush (memoized: collectParts and evaluateUncached both ask).
bool pushesDown(Evaluator& ev, const scad::Node& node, Mat4* m) {
  if (!pushableMatrix(node, m)) return false;
  if (isTranslation(*m)) return true;
  auto it = ev.safe.find(&node);
  if (it != ev.safe.end()) return it->second;
  bool ok = safeToPush(ev, node, *m);
  ev.safe[&node] = ok;
  return ok;
}

/// The parts whose union is `node` transformed by `chain` (a pure3D subtree).
void collectParts(Evaluator& ev, const scad::Node& node, const std::vector<Mat4>& chain,
                  std::vector<Part>* out) {
  if (node.isBackground) return;
  bool translation = std::all_of(chain.begin(), chain.end(), isTranslation);
  if (translation && reused(ev, node)) {
    out->push_back(Part{evaluateNode(ev, node), chain});
    return;
  }
  if (unionLike(node.name)) {
    for (const auto& c : node.children) {
      if (c) collectParts(ev, *c, chain, out);
    }
    return;
  }
  Mat4 m;
  if (pushesDown(ev, node, &m)) {
    std::vector<Mat4> inner = chain;
    inner.push_back(m);
    for (const auto& c : node.children) {
      if (c) collectParts(ev, *c, inner, out);
    }
    return;
  }
  const std::string& n = node.name;
  if (!chain.empty() && (n == "difference" || n == "intersection" || n == "hull")) {
    out->push_back(Part{evaluatePushed(ev, node, chain), {}});
    return;
  }
  out->push_back(Part{evaluateNode(ev, node), chain});
}

/// difference/intersection/hull of a pure3D subtree with `chain` applied to its operands
/// (these operations commute with invertible affine maps).
Geometry evaluatePushed(Evaluator& ev, const scad::Node& node, const std::vector<Mat4>& chain) {
  std::vector<Geometry> kids;
  for (const auto& c : node.children) {
    if (!c) continue;
    std::vector<Part> parts;
    collectParts(ev, *c, chain, &parts);
    kids.push_back(joinParts(ev, parts));
    if (ev.failed) return Geometry::empty();
  }
  if (node.name == "difference") return difference3D(ev, kids);
  if (node.name == "intersection") return intersection3D(ev, kids);
  std::vector<Geometry> solids;
  for (const auto& g : kids) {
    if (g.is3D()) solids.push_back(g);
  }
  return hull3D(ev, solids);
}

void countUses(Evaluator& ev, const scad::Node& node) {
  ++ev.useCount[ev.key(node)];
  for (const auto& c : node.children) {
    if (c) countUses(ev, *c);
  }
}

Geometry evaluateUncached(Evaluator& ev, const scad::Node& node) {
  const std::string& name = node.name;
  bool failed = false;
  if (name == "cube") {
    PolyMesh pm;
    return makeCube(node, &pm) ? Geometry::of(std::move(pm)) : Geometry::empty();
  }
  if (name == "sphere" || name == "cylinder") {
    PolyMesh pm;
    bool ok = name == "sphere" ? makeSphere(node, ev.warn, &pm, &failed)
                               : makeCylinder(node, ev.warn, &pm, &failed);
    if (failed) ev.failed = true;
    return ok ? Geometry::of(std::move(pm)) : Geometry::empty();
  }
  if (name == "polyhedron") {
    PolyMesh pm;
    return makePolyhedron(node, ev.warn, &pm) ? Geometry::of(std::move(pm)) : Geometry::empty();
  }
  if (name == "import" || name == "import_stl" || name == "import_off") return import3D(ev, node);
  if (is2DNodeName(name)) return evaluate2D(ev, node);

  // Unions and transforms of 3D-only subtrees: one flattened union with the transforms
  // pushed down (see collectParts). pure3D first: it is cheap, safeToPush is not.
  Mat4 pushed;
  bool isMatrix = name == "multmatrix";
  if ((unionLike(name) || isMatrix) && pure3D(ev, node) &&
      (!isMatrix || pushesDown(ev, node, &pushed))) {
    std::vector<Mat4> chain;
    if (isMatrix) chain.push_back(pushed);
    std::vector<Part> parts;
    for (const auto& c : node.children) {
      if (c) collectParts(ev, *c, chain, &parts);
    }
    return joinParts(ev, parts);
  }
  std::vector<Geometry> kids = evaluateChildren(ev, node);
  int dim = 0;
  std::vector<Geometry> same = sameDimension(ev, node, kids, &dim);
  if (dim == 0) return Geometry::empty();

  if (name == "multmatrix") {
    Mat4 m;
    if (!matrixOf(node, &m)) m = identity4();
    for (const auto& row : m) {
      for (double x : row) {
        if (!std::isfinite(x)) {
          ev.warn(
              "WARNING: Transformation matrix contains Not-a-Number and/or Infinity - "
              "removing object." +
              locationSuffix(node));
          return Geometry::empty();
        }
      }
    }
    Geometry g = dim == 2 ? boolean2D(ev, BoolOp::Union, same) : unionAll(ev, same);
    if (g.isEmpty()) return g;
    return dim == 2 ? transform2D(g, m) : transform3D(ev, g, m);
  }
  if (name == "difference") {
    return dim == 2 ? boolean2D(ev, BoolOp::Difference, same) : difference3D(ev, same);
  }
  if (name == "intersection") {
    return dim == 2 ? boolean2D(ev, BoolOp::Intersection, same) : intersection3D(ev, same);
  }
  if (name == "hull") return dim == 2 ? hull2D(ev, same) : hull3D(ev, same);
  if (name == "minkowski") return dim == 2 ? minkowski2D(ev, same) : minkowski3D(ev, same);
  if (name == "resize") {
    Geometry g = dim == 2 ? boolean2D(ev, BoolOp::Union, same) : unionAll(ev, same);
    if (g.isEmpty()) return g;
    return resize3D(ev, node, g);
  }
  if (name == "render") {
    if (dim == 2) return boolean2D(ev, BoolOp::Union, same);
    Geometry g = unionAll(ev, same);
    return g;
  }
  // group, union, color, root, user modules, for/if/let/echo/assert/children groups.
  return dim == 2 ? boolean2D(ev, BoolOp::Union, same) : unionAll(ev, same);
}

}  // namespace

Geometry evaluateNode(Evaluator& ev, const scad::Node& node) {
  if (node.isBackground) return Geometry::empty();
  const std::string& k = ev.key(node);
  auto it = ev.cache.find(k);
  if (it != ev.cache.end()) return it->second;
  Geometry g = evaluateUncached(ev, node);
  ev.cache.emplace(k, g);
  return g;
}

std::vector<Geometry> evaluateChildren(Evaluator& ev, const scad::Node& node) {
  std::vector<Geometry> out;
  out.reserve(node.children.size());
  for (const auto& c : node.children) {
    if (c) out.push_back(evaluateNode(ev, *c));
  }
  return out;
}

std::string resolvePath(Evaluator& ev, const scad::Node& node, const std::string& file) {
  if (file.empty() || file[0] == '/') return file;
  std::string dir = ev.baseDirectory;
  if (node.loc.file && !node.loc.file->empty()) {
    const std::string& where = *node.loc.file;
    size_t slash = where.find_last_of('/');
    if (where[0] == '/') {
      dir = slash == std::string::npos ? "" : where.substr(0, slash);
    } else if (slash != std::string::npos) {
      dir = (dir.empty() ? std::string(".") : dir) + "/" + where.substr(0, slash);
    }
  }
  std::error_code ec;
  std::filesystem::path full =
      std::filesystem::absolute(std::filesystem::path(dir.empty() ? "." : dir) / file, ec);
  return ec ? (dir.empty() ? file : dir + "/" + file) : full.lexically_normal().string();
}

RenderResult render(const scad::Node& root, const DiagnosticSink& sink) {
  return render(root, sink, RenderOptions());
}

RenderResult render(const scad::Node& root, const DiagnosticSink& sink,
                    const RenderOptions& options) {
  RenderResult r;
  Evaluator ev([&](const std::string& line) {
    if (sink) sink(line);
  });
  ev.baseDirectory = options.baseDirectory;
  countUses(ev, root);
  if (!root.isBackground && pure3D(ev, root)) {
    // A 3D-only tree: its top-level union is never an operand of another boolean, so
    // disjoint clusters are exported side by side and their transforms done in doubles.
    std::vector<Part> parts;
    collectParts(ev, root, {}, &parts);
    bool any = false;
    joinParts(ev, parts, &r.mesh, &any);
    if (ev.failed) {
      r = RenderResult();
      r.status = 1;
      r.error = "geometry error";
      return r;
    }
    r.dimension = any ? 3 : 0;
    return r;
  }
  Geometry g = evaluateNode(ev, root);
  if (ev.failed) {
    r.status = 1;
    r.error = "geometry error";
    return r;
  }
  if (g.isEmpty()) return r;
  if (g.is2D()) {
    r.dimension = 2;
    for (const auto& o : g.poly2->outlines) {
      std::vector<std::array<double, 2>> pts(o.points.begin(), o.points.end());
      r.outlines.push_back(std::move(pts));
    }
    return r;
  }
  r.dimension = 3;
  if (g.kind == Geometry::Kind::Mesh3D) {
    polyMeshToMesh(*g.mesh, &r.mesh);
  } else {
    ev.backend->toTriangles(g.solid, &r.mesh.vertices, &r.mesh.triangles);
  }
  return r;
}

}  // namespace csg
