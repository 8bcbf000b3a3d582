rotate([1, "b", 5]) cube();
rotate(["a", 2, 5]) cube();
rotate([1, 2, "c"]) cube();
rotate([1, 2, 3, 4]) cube();
rotate([]) cube();
