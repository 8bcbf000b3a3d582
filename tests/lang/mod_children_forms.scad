// children() forms: nesting, repeats, loops, computed indices, reversed and empty selections, $ variables assigned in the child block.
module m() { echo("m", $children); children(); } m() m() m() echo($parent_modules);
module m(n) { if (n > 0) m(n - 1) { children(); echo("level", n); } else children(); } m(3) echo("base");
module a() children(); module b() a() children(); b() b() echo("deep", $parent_modules, parent_module(0), parent_module(1), parent_module(2), parent_module(3));
module m() { children(0); children(0); } m() { echo("only first"); echo("second"); }
module m() let (c = $children) echo(c); m() { cube(); cube(); }
module m() echo([for (i = [0:$children-1]) i]); m() { cube(); sphere(); }
module m() { for (i = [0:1]) children(); } m() echo("twice");
module m() children([1:-1:0]); m() { echo(0); echo(1); }
module m() children([]); m() echo("never");
module m() children([0, 0, 1]); m() { echo("a"); echo("b"); }
