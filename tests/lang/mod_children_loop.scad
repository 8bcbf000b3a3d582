// children() in loops and with computed indices.
module rev() for (i = [$children - 1:-1:0]) children(i);
rev() { echo("a"); echo("b"); echo("c"); }
module odd() for (i = [1:2:$children - 1]) children(i);
odd() { echo(0); echo(1); echo(2); echo(3); echo(4); }
module all() children([0:$children - 1]);
all() { echo("x"); echo("y"); }
