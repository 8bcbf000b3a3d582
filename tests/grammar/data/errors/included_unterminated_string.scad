a = 1;
include <inc/unterminated_string.scad>
b = 2;
