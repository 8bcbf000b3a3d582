// import off
// compare: counts
import("data/tetra.off");
