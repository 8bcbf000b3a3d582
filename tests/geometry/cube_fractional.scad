// cube fractional
// compare: counts
cube([0.1, 0.25, 7.5], center = true);
