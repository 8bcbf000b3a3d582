// Private interface inside csg/: the Geometry value that flows up the node tree while it is
// evaluated, and the hooks by which the 3D evaluator (evaluate.cpp, owned by the 3D engineer)
// hands 2D nodes to the 2D code (owned by the 2D engineer) and back.
//
// Why a private header: CGAL and Clipper never appear in csg/include/csg/csg.h, but the two
// halves of csg/ still need to exchange polygons and meshes. Everything here is plain data;
// the exact 3D solid is an opaque handle that only nef_backend.cpp can open.
#pragma once

#include <array>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "interpreter/interpreter.h"

namespace csg {

using Vec2 = std::array<double, 2>;
using Vec3 = std::array<double, 3>;
/// Row-major 4x4 affine matrix, as in multmatrix([[...],[...],[...],[0,0,0,1]]).
using Mat4 = std::array<std::array<double, 4>, 4>;

// ----- 2D -----------------------------------------------------------------------------

/// One closed contour. `positive` follows OpenSCAD's Outline2d: an outer boundary (true) or a
/// hole (false) after sanitization; before sanitization orientation is whatever the source
/// produced and Clipper decides (even-odd / non-zero as OpenSCAD does).
struct Outline2 {
  std::vector<Vec2> points;
  bool positive = true;
};

/// A 2D shape: a set of outlines. `sanitized` means it went through Clipper (outer contours
/// counter-clockwise, holes clockwise, no self-intersections).
struct Polygon2 {
  std::vector<Outline2> outlines;
  bool sanitized = false;
};

// ----- 3D -----------------------------------------------------------------------------

/// A polygon soup as OpenSCAD's PolySet: each face is a planar polygon whose vertices are
/// counter-clockwise seen from outside (outward normal by the right-hand rule).
/// `convex` is a hint that the whole solid is convex (a primitive or a hull), which
/// lets minkowski skip convex decomposition.
struct PolyMesh {
  std::vector<std::vector<Vec3>> faces;
  bool convex = false;
};

/// Opaque exact solid owned by a Backend (a Nef polyhedron for the Nef backend).
class Solid {
 public:
  virtual ~Solid() = default;
};
using SolidPtr = std::shared_ptr<const Solid>;

struct BBox3 {
  Vec3 min{0, 0, 0}, max{0, 0, 0};
  bool empty = true;
  void add(const Vec3& p);
  bool overlaps(const BBox3& o) const;
};

// ----- the value flowing up the tree --------------------------------------------------

struct Geometry {
  enum class Kind { Empty, Polygon2D, Mesh3D, Solid3D };
  Kind kind = Kind::Empty;
  std::shared_ptr<const Polygon2> poly2;  // kind == Polygon2D
  std::shared_ptr<const PolyMesh> mesh;   // kind == Mesh3D (not yet converted to exact form)
  SolidPtr solid;                         // kind == Solid3D (exact)

  bool isEmpty() const { return kind == Kind::Empty; }
  bool is2D() const { return kind == Kind::Polygon2D; }
  bool is3D() const { return kind == Kind::Mesh3D || kind == Kind::Solid3D; }

  static Geometry empty() { return {}; }
  static Geometry of(Polygon2 p) {
    Geometry g;
    g.kind = Kind::Polygon2D;
    g.poly2 = std::make_shared<const Polygon2>(std::move(p));
    return g;
  }
  static Geometry of(PolyMesh m) {
    Geometry g;
    g.kind = Kind::Mesh3D;
    g.mesh = std::make_shared<const PolyMesh>(std::move(m));
    return g;
  }
  static Geometry of(SolidPtr s) {
    Geometry g;
    g.kind = Kind::Solid3D;
    g.solid = std::move(s);
    return g;
  }
};

// ----- the boolean seam (DESIGN.md: csg::Backend) ------------------------------------

enum class BoolOp { Union, Difference, Intersection };

/// Exact 3D booleans. The Nef backend (nef_backend.cpp) is the reference; a corefinement
/// backend can be added beside it later without touching the evaluator.
class Backend {
 public:
  virtual ~Backend() = default;
  /// Converts a polygon soup to an exact solid; null with `error` set when it cannot
  /// (e.g. not closed). An empty mesh gives an empty solid.
  virtual SolidPtr fromMesh(const PolyMesh& mesh, std::string* error) = 0;
  virtual SolidPtr apply(BoolOp op, const SolidPtr& a, const SolidPtr& b) = 0;
  virtual SolidPtr transform(const SolidPtr& s, const Mat4& m) = 0;
  virtual bool isEmpty(const SolidPtr& s) = 0;
  /// Boundary polygons (holes bridged), counter-clockwise from outside.
  virtual PolyMesh toMesh(const SolidPtr& s) = 0;
  /// Triangulated boundary in the plain exported form.
  virtual void toTriangles(const SolidPtr& s, std::vector<Vec3>* vertices,
                           std::vector<std::array<int, 3>>* triangles) = 0;
  virtual BBox3 bbox(const SolidPtr& s) = 0;
  virtual size_t facetCount(const SolidPtr& s) = 0;
};

/// Polygon soups enter the Nef backend with their coordinates on a grid of 1/kGridScale
/// units, as in OpenSCAD 2021.01 (nef_backend.cpp, snapToGrid); a vertex moves by less than
/// kGridScale^-1 per axis. Code that relies on a gap surviving the conversion (concatenating
/// disjoint soups) keeps gaps wider than kGridGap.
constexpr double kGridScale = 1048576.0;  // 2^20
constexpr double kGridGap = 4.0 / kGridScale;

/// The Nef_polyhedron_3 backend over an exact kernel.
std::unique_ptr<Backend> makeNefBackend();

// ----- evaluation context shared by both halves ---------------------------------------

/// Emits one diagnostic line exactly as openscad prints it ("WARNING: ...").
using Warn = std::function<void(const std::string& line)>;

class Evaluator;

/// Evaluates a child node to geometry (memoized by subtree text). The 2D code calls this to
/// get its children.
Geometry evaluateNode(Evaluator& ev, const scad::Node& node);
/// The children of `node` evaluated in order (empty ones included as Empty).
std::vector<Geometry> evaluateChildren(Evaluator& ev, const scad::Node& node);
/// The diagnostic sink of this evaluation.
const Warn& warner(Evaluator& ev);
/// The boolean backend of this evaluation.
Backend& backend(Evaluator& ev);
/// The file a node's `file` parameter names: absolute paths as given, relative ones against
/// the folder of the file the node was instantiated in (as openscad resolves import/surface).
std::string resolvePath(Evaluator& ev, const scad::Node& node, const std::string& file);
/// A 3D geometry as polygons (converts an exact solid to its boundary).
PolyMesh meshOf(Evaluator& ev, const Geometry& g);

// ----- tessellation helpers (tessellate.cpp, 3D engineer) -----------------------------

/// OpenSCAD's get_fragments_from_r: $fn > 0 ? max($fn, 3) : ceil(max(min(360/$fa, r*2pi/$fs), 5));
/// $fa and $fs clamped to >= 0.01; r below GRID_FINE gives 3. Huge $fn is capped at
/// kMaxFragments (see fragmentCapMessage).
int fragmentsFromR(double r, double fn, double fs, double fa);
/// Fragment counts above this are clamped (with a warning) so a typo like $fn=1e9 can neither
/// hang nor exhaust memory.
constexpr int kMaxFragments = 10000;
/// Degree trigonometry exact at multiples of 30 and 45 degrees, as OpenSCAD's sin_degrees.
double sinDeg(double deg);
double cosDeg(double deg);
/// $fn/$fa/$fs of a node ("$fn", "$fa", "$fs" params), defaults 0/12/2.
void fragmentParams(const scad::Node& node, double* fn, double* fs, double* fa);
/// Number helpers over node params.
double paramNumber(const scad::Node& node, const std::string& key, double fallback);
bool paramBool(const scad::Node& node, const std::string& key, bool fallback);

Vec3 apply(const Mat4& m, const Vec3& p);
Mat4 identity4();
/// Matrix of a multmatrix node (its positional 4x4 param); false when malformed.
bool matrixOf(const scad::Node& node, Mat4* m);

// ----- hooks into the 2D half (2D engineer's files) -----------------------------------
// The 3D evaluator dispatches these node names to `evaluate2D`:
//   square circle polygon text import(dxf/svg) surface offset projection
//   linear_extrude rotate_extrude
// and calls the boolean/hull/minkowski/transform hooks below when every non-empty child is 2D.

/// True when `name` is one of the node names above that the 2D half evaluates.
bool is2DNodeName(const std::string& name);
/// The 2D half implements the functions from here on (stubs/twod_stub.cpp stands in until a
/// csg/src/*.cpp defines `Geometry evaluate2D(` at the start of a line; see csg/CMakeLists.txt).
/// Evaluates one of those nodes (children via evaluateChildren). May return 2D or 3D
/// geometry (extrusions and surface return Mesh3D).
Geometry evaluate2D(Evaluator& ev, const scad::Node& node);
/// union/difference/intersection of 2D children (first child is the minuend for difference).
Geometry boolean2D(Evaluator& ev, BoolOp op, const std::vector<Geometry>& children);
Geometry hull2D(Evaluator& ev, const std::vector<Geometry>& children);
Geometry minkowski2D(Evaluator& ev, const std::vector<Geometry>& children);
/// Applies the 2D part of a 4x4 matrix (x,y) to a 2D shape; reverses outlines when the
/// determinant is negative.
Geometry transform2D(const Geometry& g, const Mat4& m);

}  // namespace csg
