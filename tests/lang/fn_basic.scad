// Function definition and call.
function one() = 1;
function sq(x) = x * x;
function hyp(a, b) = sqrt(a * a + b * b);
echo(one(), sq(3), hyp(3, 4));
function vec(n) = [for (i = [0:n - 1]) i];
echo(vec(4));
function pick(c) = c ? "yes" : "no";
echo(pick(true), pick(0));
function ret_undef() = undef;
echo(ret_undef());
echo(sq(), sq(undef));
