// resize of a 2D shape, then extruded
linear_extrude(1) resize([4, 0], auto = true) circle(1, $fn = 16);
