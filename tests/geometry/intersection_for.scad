// intersection for
intersection_for(a = [0, 60, 120]) rotate([0, 0, a]) cube([6, 2, 2], center = true);
