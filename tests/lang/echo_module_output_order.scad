// Echo order across modules, loops and children.
module a() { echo("a start"); children(); echo("a end"); }
module b(i) echo("b", i);
a() { b(1); b(2); }
for (i = [0:1]) a() b(i);
echo("top");
