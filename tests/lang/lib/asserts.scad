// Helper: a function whose assert fails.
function lib_check(x) = assert(x > 0, "lib_check failed") x;
module lib_check_mod(x) { assert(x > 0, "lib_check_mod failed"); }
