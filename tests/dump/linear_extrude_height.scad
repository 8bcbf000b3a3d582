linear_extrude(5) square();
linear_extrude(height = 2.5) circle();
linear_extrude(h = 3) square();
