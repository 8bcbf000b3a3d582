// render passthrough
render(convexity = 2) difference() { cube(4, center = true); sphere(2.5, $fn = 16); }
