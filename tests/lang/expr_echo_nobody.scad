// An echo expression without a body evaluates to undef.
x = echo("only echo");
echo(x);
echo(is_undef(echo("again")));
