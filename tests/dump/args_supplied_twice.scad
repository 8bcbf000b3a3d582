cube(1, size = 2);
cube(size = 1, size = 3);
translate([1,0,0], v = [2,0,0]) cube();
cylinder(1, h = 5);
import(file = "a.stl", filename = "b.stl");
import(filename = "b.stl");
import(filename = "c.stl");
