assert(2 > 1, "ok") cube();
assert(true, 5);
x = 3;
assert(x == 3) { sphere(); cylinder(); }
