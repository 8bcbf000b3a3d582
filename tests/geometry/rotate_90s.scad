// degree trig exact at multiples of 90
// compare: counts
rotate([90, 180, 270]) cube([1, 2, 3]);
