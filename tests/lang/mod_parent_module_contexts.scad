// Probe: mod parent module contexts.
module a() { echo(parent_module(0), parent_module(1), $parent_modules); children(); }
module b() { a() children(); }
b() a() echo("x", $parent_modules);
function f() = parent_module(0);
module c() echo(f(), $parent_modules);
c();
translate([0,0,0]) c();
for (i=[0:1]) c();
if (true) c();
let (x=1) c();
intersection_for(i=[0:1]) c();
union() children();
echo(children());
module d() echo(children());
d() cube();
module e() children(0, 1);
e() { echo(1); echo(2); }
