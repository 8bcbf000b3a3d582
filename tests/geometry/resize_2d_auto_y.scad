// 2D resize: x given, y auto (follows x), then rotated in 3D
rotate([0, 0, 30]) linear_extrude(1) resize([3, 0], auto = [false, true]) square([1, 2], center = true);
