include <inc/with_use2.scad>
here();
use <inc/lib_here.scad>
use <lib_here.scad>
