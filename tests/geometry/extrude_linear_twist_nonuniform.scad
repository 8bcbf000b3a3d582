// compare: counts
// with a twist, a non-uniform scale adds no slices (one slice here)
linear_extrude(height=10, twist=10, scale=[3,1]) square(5);
