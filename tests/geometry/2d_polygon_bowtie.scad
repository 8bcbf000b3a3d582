// a self-intersecting outline splits in two triangles
// compare: counts
linear_extrude(1) polygon([[0,0],[4,4],[4,0],[0,4]]);
