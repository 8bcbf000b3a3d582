// Helper: produces warnings at known lines.
warn_a = 1;
warn_a = 2;
function warn_fn() = undefined_in_lib;
module warn_mod() echo(also_undefined_in_lib);
