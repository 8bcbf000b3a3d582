// import in boolean
difference() { import("data/box.off"); translate([1, 0.5, 0.5]) sphere(0.4, $fn = 10); }
