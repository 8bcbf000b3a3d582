// an ASCII STL cut off in the middle of a facet: refused with the file name (openscad would
// silently keep the complete facets)
// expect-exit: 1
// expect-stderr: broken_truncated.stl
// expect-stderr: is truncated
// expect-stderr: Current top level object is empty.
import("../data/broken_truncated.stl");
