// a binary STL shorter than its facet count says
// expect-exit: 1
// expect-stderr: broken_truncated_binary.stl
// expect-stderr: is truncated
import("../data/broken_truncated_binary.stl");
