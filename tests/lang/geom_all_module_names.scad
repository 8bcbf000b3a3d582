// Every builtin module name of 2021.01 is recognized (no "unknown module" warning).
cube(); sphere(); cylinder(); polyhedron(); square(); circle(); polygon();
text(""); surface(); import();
linear_extrude() square(); rotate_extrude() square(); projection() cube();
translate() cube(); rotate() cube(); scale() cube(); mirror() cube(); multmatrix() cube();
color() cube(); offset() square(); resize() cube();
union() cube(); difference() cube(); intersection() cube(); hull() cube(); minkowski() cube();
render() cube(); group() cube();
echo("all module names done");
