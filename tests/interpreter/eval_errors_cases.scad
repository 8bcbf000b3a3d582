// Errors stop evaluation with TRACE lines (expected output made by openscad 2021.01).
function inner(x) = assert(x > 0, str("bad ", x)) x;
function mid(x) = inner(x) + 1;
module m(x) { echo(mid(x)); }
module n() { for (i = [1, 0]) m(i); }
echo("start");
n();
echo("never");
