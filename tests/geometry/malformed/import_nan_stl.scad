// a NaN coordinate
// expect-exit: 1
// expect-stderr: broken_nan.stl
// expect-stderr: non-finite
import("../data/broken_nan.stl");
