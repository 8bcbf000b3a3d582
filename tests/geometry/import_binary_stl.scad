// import binary stl
import("data/wedge_binary.stl");
