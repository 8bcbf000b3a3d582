// rotate xyz
// compare: counts
rotate([30, 45, 60]) cube([3, 2, 1], center = true);
