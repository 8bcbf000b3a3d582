offset() square();
offset(chamfer = true) square();
