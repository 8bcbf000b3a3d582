// A tail-recursive function called a million levels deep from inside a module.
function loop(i, acc) = i >= 1000000 ? acc : loop(i + 1, acc + (i % 2 == 0 ? 1 : 0));
module m() echo(loop(0, 0));
m();
