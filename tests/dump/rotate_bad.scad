rotate() cube();
rotate("a") cube();
rotate(undef) cube();
rotate([1, "b", 3]) cube();
rotate(true) cube();
