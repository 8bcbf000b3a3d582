color("red", 0.5) cube();
color("red", alpha = 0.25) cube();
color([1, 0, 0], 0.5) cube();
color("#ff000080", 0.5) cube();
color([0, 0, 1, 0.3], 0.9) cube();
