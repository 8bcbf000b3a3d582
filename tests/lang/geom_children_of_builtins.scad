// Modules nest inside builtin modules; $children and parent_module see them.
module show() echo("show", $parent_modules, parent_module(1));
translate([1, 0, 0]) rotate(10) show();
union() { show(); difference() show(); }
module count() echo("count", $children);
count() { cube(); sphere(); cylinder(); }
