use <lib_here.scad>
