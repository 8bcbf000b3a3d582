#cube();
translate([1, 0, 0]) #sphere();
#union() { cube(); sphere(); }
