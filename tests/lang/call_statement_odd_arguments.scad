// let, for, intersection_for, comprehension for and children with odd argument lists.
echo(let(1) 2);
let (1) echo(1);
for (1) echo(1);
for ([0:1]) echo("x");
intersection_for ([0:1]) echo("y");
echo([for ([0:1]) 1]);
echo(let(a) a);
children(1, 2);
module m10() children(index = 0); m10() echo(1);
module m11() children(0, 1); m11() echo(1);
module m12(a) echo(a); m12(a = 1, b = 2, 3);
