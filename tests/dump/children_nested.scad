module outer() { inner() children(); }
module inner() { translate([1, 0, 0]) children(); }
outer() { cube(); sphere(); }
