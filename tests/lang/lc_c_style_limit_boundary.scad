// The C-style comprehension's iteration limit: 999,999 iterations pass, 1,000,001 do not.
x1 = [for (i = 0; i < 999999; i = i + 1) 0]; echo(len(x1));
echo(len([for (i = 0; i < 1000001; i = i + 1) 0]));
