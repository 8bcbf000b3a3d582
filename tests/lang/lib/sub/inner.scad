// Helper: the innermost library.
function inner_fn() = "inner_fn";
module inner_mod() echo("inner_mod", inner_var);
inner_var = "inner var";
echo("inner.scad top level");
