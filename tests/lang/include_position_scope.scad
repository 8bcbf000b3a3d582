// include inside a module body.
module m() {
  include <lib/defs.scad>
  echo("in m", lib_var);
}
m();
echo(lib_fn(1));
