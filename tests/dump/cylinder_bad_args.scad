cylinder(h = "a", r = [1]);
cylinder(h = undef, r = undef);
cylinder(1, 2, 3, true, 5);
cylinder(height = 3);
