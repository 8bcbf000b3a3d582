// Endless module recursion.
module forever(n) { forever(n + 1); }
echo("before");
forever(0);
echo("after");
