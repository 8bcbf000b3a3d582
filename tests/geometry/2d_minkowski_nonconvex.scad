// compare: counts
// minkowski of two non-convex polygons (Clipper)
linear_extrude(1) minkowski() { polygon([[0,0],[6,0],[6,1],[1,1],[1,5],[0,5]]); polygon([[0,0],[1,0],[0.5,0.3],[0.5,1]]); }
