color([1.25, -0.333, 1e-5, 7]) cube();
color([1, 2, 3, 4, 5]) cube();
color([1, undef, true]) cube();
color([[1], 2]) cube();
color([1, 1, 1], alpha = 3) cube();
