// an OFF file that announces 4 vertices and has 2
// expect-exit: 1
// expect-stderr: broken_truncated.off
// expect-stderr: is truncated
import("../data/broken_truncated.off");
