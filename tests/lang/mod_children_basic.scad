// children() instantiates the children of the module call.
module twice() { children(); children(); }
twice() echo("child");
module wrap() { echo("before children"); children(); echo("after children"); }
wrap() { echo("c1"); echo("c2"); }
wrap();
module count() echo($children);
count();
count() echo("x");
count() { echo("a"); echo("b"); echo("c"); }
