// A $ variable assigned in a child block does not override the module's own value for that child.
module m() { $x = 1; children(); } module n() echo($x); m() { n(); $x = 5; n(); }
