union() { echo("in union"); cube(); }
translate([1, 0, 0]) echo("in translate");
