// Stand-in for the 2D half of csg/ until it lands: 2D nodes evaluate to nothing, with a
// warning, so the 3D half links and runs on its own. Compiled only when no csg/src/*.cpp
// defines evaluate2D (csg/CMakeLists.txt).
#include "geometry.h"

namespace csg {

bool is2DNodeName(const std::string& name) {
  return name == "square" || name == "circle" || name == "polygon" || name == "text" ||
         name == "surface" || name == "offset" || name == "projection" ||
         name == "linear_extrude" || name == "rotate_extrude";
}
Geometry transform2D(const Geometry& g, const Mat4&) { return g; }

Geometry evaluate2D(Evaluator& ev, const scad::Node& node) {
  warner(ev)("WARNING: 2D module " + node.name + "() is not supported in this build");
  return Geometry::empty();
}
Geometry boolean2D(Evaluator&, BoolOp, const std::vector<Geometry>&) { return Geometry::empty(); }
Geometry hull2D(Evaluator&, const std::vector<Geometry>&) { return Geometry::empty(); }
Geometry minkowski2D(Evaluator&, const std::vector<Geometry>&) { return Geometry::empty(); }

}  // namespace csg
