// && and || take truthiness of any value and yield booleans; they short-circuit.
echo(true && true, true && false, false || true, false || false);
echo(1 && 2, 0 || "", "a" && [1], [] || undef);
echo(undef && true, undef || true);
function boom() = echo("evaluated") true;
echo(false && boom());
echo(true || boom());
echo(true && boom());
echo(false || boom());
echo(!(1 && 0) || 0);
