offset(2) square();
offset(r = 0.5) circle();
offset(r = -1) square(3);
