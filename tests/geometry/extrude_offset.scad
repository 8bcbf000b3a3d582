// extrude offset
linear_extrude(1) offset(r = 0.5, $fn = 12) square(2);
