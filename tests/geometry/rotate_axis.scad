// rotate axis
// compare: counts
rotate(a = 40, v = [1, 1, 0]) cylinder(h = 3, r = 1, $fn = 10);
