// Variables defined in a module are local to it.
g = "global";
module m() { g = "local"; l = "only here"; echo(g, l); }
m();
echo(g);
echo(l);
module args(g) { echo("param", g); }
args("given");
args();
