// Too many arguments and unknown parameters.
module m(a) echo(a = a);
m(1, 2);
m(1, 2, 3);
m(b = 5);
m(a = 1, a = 2);
m(1, a = 2);
module none() echo("none");
none(1);
none(x = 1);
