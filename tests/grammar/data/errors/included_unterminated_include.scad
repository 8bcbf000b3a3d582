a = 1;
include <inc/unterminated_include.scad>
b = 2;
