rotate([90, 0, 0]) cube();
rotate([0, 90, 0]) cube();
rotate([0, 0, 90]) cube();
rotate([10, 20, 30]) cube();
rotate(a = [45, 45]) cube();
rotate([30]) cube();
