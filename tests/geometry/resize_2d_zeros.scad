// 2D resize with newsize all zeros: the shape is unchanged
// compare: counts
linear_extrude(1) resize([0, 0], auto = true) circle(2, $fn = 12);
