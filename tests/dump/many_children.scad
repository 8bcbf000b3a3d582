union() { for (i = [0 : 9]) translate([i, 0, 0]) cube(); }
