// 2D resize of a square to an exact new size (both axes given), extruded
// compare: counts
linear_extrude(1) resize([6, 2]) square([2, 3]);
