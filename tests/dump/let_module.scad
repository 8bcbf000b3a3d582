let (a = 2, b = a * 3) cube([a, b, 1]);
let () sphere();
let (x = 1) { cube(x); sphere(x); }
