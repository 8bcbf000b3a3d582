// surface() from a .dat height map, plain and centered
surface(file="surface_heights.dat");
translate([0,6,0]) surface(file="surface_heights.dat", center=true, convexity=2);
