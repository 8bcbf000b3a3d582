// Calling unknown functions.
echo(no_such_function());
echo(no_such_function(1) + 1);
x = nothing_here(1, 2, 3);
echo(x);
