color("Red", 0.3) cube();
color(" red") cube();
color("#FFF", alpha = 0.5) cube();
color("transparent") cube();
color(c = "blue", alpha = undef) cube();
