module each() { for (i = [0 : $children - 1]) translate([i, 0, 0]) children(i); }
each() { cube(); sphere(); cylinder(); }
