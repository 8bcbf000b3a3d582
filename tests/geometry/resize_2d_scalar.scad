// 2D resize with a scalar newsize (as openscad 2021.01 treats it), extruded
// compare: counts
linear_extrude(1) resize(3) square([1, 2]);
