// a face index past the end of points: warned as openscad does, the face is dropped
// expect-exit: 0
// expect-stderr: WARNING: Point index 5 is out of bounds (from faces[3][2]) in file polyhedron_bad_index.scad, line 5
// expect-stderr: WARNING: PolySet has degenerate polygons
polyhedron(points = [[0,0,0],[1,0,0],[0,1,0],[0,0,1]], faces = [[0,1,2],[0,3,1],[0,2,3],[1,3,5]]);
