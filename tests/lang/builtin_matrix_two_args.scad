// Two-argument builtins on pairs of value types.
vals = [undef, true, 2, "s", [1, 2, 3], [0:2]];
for (a = vals, b = vals) echo(a, b, atan2(a, b), pow(a, b), log(a, b), min(a, b), max(a, b), cross(a, b), lookup(a, b), search(a, b));
