// Included files include other files relative to themselves.
include <lib/includes_sub.scad>
echo(includes_sub_var, inner_var, inner_fn());
inner_mod();
