// import quads off
// compare: counts
import("data/box.off");
