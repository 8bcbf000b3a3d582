// Module recursion a few thousand levels deep.
module down(n) { if (n > 0) down(n - 1); else echo("bottom reached"); }
down(2000);
