offset(r = 1, delta = 2) square();
offset(1, delta = 2) square();
