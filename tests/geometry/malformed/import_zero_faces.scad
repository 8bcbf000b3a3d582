// an STL with no facets
// expect-exit: 1
// expect-stderr: broken_zero_faces.stl
// expect-stderr: contains no faces
// expect-stderr: Current top level object is empty.
import("../data/broken_zero_faces.stl");
