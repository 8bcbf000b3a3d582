// A number with an exponent marker but no digits after a sign.
echo(1e+);
