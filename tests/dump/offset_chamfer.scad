offset(delta = 1, chamfer = true) square();
offset(delta = 1, chamfer = false) square();
offset(delta = 1, chamfer = 1) square();
offset(r = 1, chamfer = true) square();
