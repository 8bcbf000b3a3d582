// children() forms: nesting, repeats, loops, computed indices, reversed and empty selections, $ variables assigned in the child block.
module m2() { echo("m2", $children); children(); } m2() m2() m2() echo($parent_modules);
module m3(n) { if (n > 0) m3(n - 1) { children(); echo("level", n); } else children(); } m3(3) echo("base");
module a() children(); module b() a() children(); b() b() echo("deep", $parent_modules, parent_module(0), parent_module(1), parent_module(2), parent_module(3));
module m5() { children(0); children(0); } m5() { echo("only first"); echo("second"); }
module m6() let (c = $children) echo(c); m6() { cube(); cube(); }
module m7() echo([for (i = [0:$children-1]) i]); m7() { cube(); sphere(); }
module m8() { for (i = [0:1]) children(); } m8() echo("twice");
module m9() children([1:-1:0]); m9() { echo(0); echo(1); }
module m10() children([]); m10() echo("never");
module m11() children([0, 0, 1]); m11() { echo("a"); echo("b"); }
