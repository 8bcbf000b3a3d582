// Defaults, named and positional arguments to modules.
module m(a, b = 2, c = "c") echo(a = a, b = b, c = c);
m(1);
m(1, 3);
m(1, 3, 4);
m(c = "named", a = 0);
m(b = undef);
m(1, c = 9);
m(a = 1, 2);
