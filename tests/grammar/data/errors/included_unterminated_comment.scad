a = 1;
include <inc/unterminated_comment.scad>
b = 2;
