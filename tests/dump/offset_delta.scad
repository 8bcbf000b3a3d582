offset(delta = 1) square();
offset(delta = -0.5) square(2);
