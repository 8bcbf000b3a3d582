// Unknown names warn and evaluate to undef.
echo(nope);
echo(nope + 1);
x = still_nope;
echo(x);
module m() { echo(inside_nope); }
m();
function f() = fn_nope;
echo(f());
echo([for (i = [0:1]) lc_nope]);
