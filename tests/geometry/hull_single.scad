// hull single
hull() cube([1, 2, 3]);
