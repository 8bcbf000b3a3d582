// use of a library that includes a file: its functions are visible, variables and literals are not.
use <lib/use_includes.scad>
wrap() { echo("a"); echo("b"); }
echo(from_inc());
echo(inc_fn(1));
echo(call_fl(3));
echo(fl);
echo(inc_var);
