include <inc/with_use.scad>
m();
