color("notacolor") cube();
color() cube();
color(undef) cube();
color(5) cube();
color([1, "a", 0]) cube();
color("red", "x") cube();
