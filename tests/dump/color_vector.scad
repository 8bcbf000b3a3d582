color([1, 0, 0]) cube();
color([0.2, 0.4, 0.6, 0.8]) cube();
color(c = [0, 1, 0]) cube();
color([0.5, 0.5]) cube();
color([2, -1, 0.5]) cube();
