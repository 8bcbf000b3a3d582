include <lib/shapes.scad>
shape_pair();
