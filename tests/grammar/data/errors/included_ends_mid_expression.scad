a = 1;
include <inc/ends_mid_expression.scad>
b = 2;
