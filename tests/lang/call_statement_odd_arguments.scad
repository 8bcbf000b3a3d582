// let, for, intersection_for, comprehension for and children with odd argument lists.
echo(let(1) 2);
let (1) echo(1);
for (1) echo(1);
for ([0:1]) echo("x");
intersection_for ([0:1]) echo("y");
echo([for ([0:1]) 1]);
echo(let(a) a);
children(1, 2);
module m() children(index = 0); m() echo(1);
module m() children(0, 1); m() echo(1);
module m(a) echo(a); m(a = 1, b = 2, 3);
