// Helper: included by lib/use_includes.scad.
function inc_fn(x) = x + 1000;
inc_var = "inc var";
