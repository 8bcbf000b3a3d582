// parent_module(n) and $parent_modules.
module a() { echo("in a", $parent_modules, parent_module(0), parent_module(1)); children(); }
module b() { echo("in b", $parent_modules, parent_module(0), parent_module(1), parent_module(2)); children(); }
module c() { echo("in c", $parent_modules, parent_module(), parent_module(1), parent_module(2), parent_module(3)); }
a() b() c();
b();
echo("top", $parent_modules, parent_module(0));
echo(parent_module(-1), parent_module(99));
