offset(r = 1, $fn = 16) square();
offset(delta = 1, $fa = 2, $fs = 0.3) square();
