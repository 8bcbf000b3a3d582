// An error stops the whole evaluation.
echo("one");
function f() = assert(false, "stop") 1;
module m() echo("in m", f());
m();
echo("two");
