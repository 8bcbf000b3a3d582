// import ascii stl
import("data/wedge_ascii.stl");
