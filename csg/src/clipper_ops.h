// 2D booleans, offsets and sanitation through Clipper 6.4.2, the way OpenSCAD 2021.01 uses it:
// coordinates are scaled by a fixed 2^16 and truncated toward zero (what a double -> cInt cast
// does), every result is cleaned with Clipper's CleanPolygon (default distance) and read back
// with `positive` taken from the contour's orientation.
//
// Clipper is light, so its types may appear in this private header; nothing outside the 2D
// files includes it.
#pragma once

#include <polyclipping/clipper.hpp>
#include <vector>

#include "geometry.h"

namespace csg {

/// OpenSCAD 2021.01's fixed-point scale for Clipper (checked against its SVG output: 1e-4
/// becomes 6/65536, -1e-4 becomes -6/65536).
constexpr double kClipperScale = 65536.0;

/// Paths in Clipper's integer space. For a sanitized polygon each path is oriented to match
/// its `positive` flag (so mirrored shapes keep their holes); unsanitized outlines are passed
/// as they are (the fill rule decides).
ClipperLib::Paths toClipper(const Polygon2& poly);
/// All contours of a tree (outer and holes), cleaned, as a sanitized polygon.
Polygon2 fromClipper(const ClipperLib::PolyTree& tree);

/// OpenSCAD's sanitation of a polygon that did not come out of Clipper: a union with the
/// even-odd rule (so overlapping `polygon(paths)` cancel, self-intersections are split).
Polygon2 sanitize(const Polygon2& poly);
/// A sanitized copy (no work when `poly.sanitized`).
Polygon2 ensureSanitized(const Polygon2& poly);

/// union / difference / intersection of polygons in order (the first is the subject of a
/// difference), non-zero fill, as OpenSCAD's ClipperUtils::apply. Unsanitized inputs are
/// sanitized first. Intersection of more than two is done pairwise, left to right.
Polygon2 clipperBoolean(BoolOp op, const std::vector<const Polygon2*>& polys);

/// Clipper offset of a polygon by `delta` (model units), with `arcTolerance` in model units.
Polygon2 offsetPolygon(const Polygon2& poly, double delta, ClipperLib::JoinType join,
                       double miterLimit, double arcTolerance);

/// 2D Minkowski sum of polygons in order (Clipper's MinkowskiSum of each pair of outlines,
/// unioned with the non-zero rule).
Polygon2 minkowskiPolygons(const std::vector<const Polygon2*>& polys);

/// Union of polygons given directly as Clipper paths with the non-zero rule (projection).
Polygon2 unionPathsNonZero(const ClipperLib::Paths& paths, bool strictlySimple);

/// Signed area (outer contours positive when they are counter-clockwise).
double signedArea(const std::vector<Vec2>& outline);
/// Sum of signed areas of all outlines.
double polygonArea(const Polygon2& poly);

}  // namespace csg
