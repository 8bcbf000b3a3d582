// A function definition without "= expression".
function f(x);
echo(f(1));
