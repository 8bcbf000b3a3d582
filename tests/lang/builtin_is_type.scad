// The is_ type predicates on every kind of value.
vals = [undef, true, false, 0, 1.5, 1 / 0, 0 / 0, "", "s", [], [1], [0:2], function(x) x];
for (v = vals) echo(v, is_undef(v), is_bool(v), is_num(v), is_string(v), is_list(v), is_function(v));
echo(is_undef(), is_num(), is_list(1, 2));
echo(is_undef(no_such_variable));
