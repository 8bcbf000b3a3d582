translate() cube();
translate(5) cube();
translate("a") cube();
translate([1, 2, 3, 4]) cube();
translate([1, "x", 3]) cube();
translate([1]) cube();
