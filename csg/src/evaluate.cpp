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

/// The exact solid of a 3D geometry; null (and an ERROR) when a mesh cannot become one.
SolidPtr solidOf(Evaluator& ev, const Geometry& g) {
  if (g.kind == Geometry::Kind::Solid3D) return g.solid;
  if (g.kind != Geometry::Kind::Mesh3D) return nullptr;
  std::string why;
  SolidPtr s = ev.backend->fromMesh(*g.mesh, &why);
  if (!s) {
    ev.warn("ERROR: CGAL error in CGALUtils::createNefPolyhedronFromGeometry(): " + why);
  }
  return s;
}

Geometry fromSolid(Evaluator& ev, SolidPtr s) {
  if (!s || ev.backend->isEmpty(s)) return Geometry::empty();
  return Geometry::of(std::move(s));
}

}  // namespace

Geometry unionAll(Evaluator& ev, const std::vector<Geometry>& input) {
  std::vector<Geometry> parts;
  for (const auto& g : input) {
    if (g.is3D()) parts.push_back(g);
  }
  if (parts.empty()) return Geometry::empty();
  if (parts.size() == 1) return parts[0];
  // Cluster by bounding-box overlap (touching counts as overlap): only parts inside a
  // cluster need an exact union; clusters are disjoint and are concatenated.
  size_t n = parts.size();
  std::vector<BBox3> boxes(n);
  for (size_t i = 0; i < n; ++i) boxes[i] = bboxOf(ev, parts[i]);
  std::vector<size_t> parent(n);
  for (size_t i = 0; i < n; ++i) parent[i] = i;
  auto find = [&](size_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (size_t i = 0; i < n; ++i) {
    for (size_t j = i + 1; j < n; ++j) {
      if (boxes[i].overlaps(boxes[j])) parent[find(i)] = find(j);
    }
  }
  std::map<size_t, std::vector<size_t>> clusters;
  for (size_t i = 0; i < n; ++i) clusters[find(i)].push_back(i);
  std::vector<Geometry> merged;
  for (auto& kv : clusters) {
    if (kv.second.size() == 1) {
      merged.push_back(parts[kv.second[0]]);
      continue;
    }
    // Smallest first, as OpenSCAD 2021.01: a priority queue on facet count.
    using Item = std::pair<size_t, SolidPtr>;
    auto cmp = [](const Item& a, const Item& b) { return a.first > b.first; };
    std::vector<Item> heap;
    for (size_t i : kv.second) {
      SolidPtr s = solidOf(ev, parts[i]);
      if (!s) {
        ev.failed = true;
        return Geometry::empty();
      }
      heap.emplace_back(facetsOf(ev, parts[i]), s);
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
    merged.push_back(fromSolid(ev, heap[0].second));
  }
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
    if (!s) {
      ev.failed = true;
      return Geometry::empty();
    }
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
  if (!acc) {
    ev.failed = true;
    return Geometry::empty();
  }
  for (const auto& c : cutters) {
    SolidPtr s = solidOf(ev, c);
    if (!s) {
      ev.failed = true;
      return Geometry::empty();
    }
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
    if (!s)
      acc = nullptr;
    else
      acc = ev.backend->apply(BoolOp::Intersection, acc, s);
  }
  if (!acc) {
    ev.failed = true;
    return Geometry::empty();
  }
  return fromSolid(ev, acc);
}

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
    for (const auto& p : f) poly.push_back(apply(m, p));
    if (flip) std::reverse(poly.begin(), poly.end());
    out.faces.push_back(std::move(poly));
  }
  return Geometry::of(std::move(out));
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
  BBox3 b;
  if (g.is2D()) {
    for (const auto& o : g.poly2->outlines) {
      for (const auto& p : o.points) b.add({p[0], p[1], 0});
    }
  } else {
    b = bboxOf(ev, g);
  }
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
  return g.is2D() ? transform2D(g, m) : transform3D(ev, g, m);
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
