// Builtin functions with named arguments.
echo(sin(x = 30));
echo(max(a = 1, b = 2));
echo(len(v = [1]));
echo(str(a = "x"));
echo(concat(a = [1], [2]));
echo(search(match_value = 1, string_or_vector = [1]));
echo(rands(min_value = 0, max_value = 1, value_count = 1) [0] >= 0);
echo(lookup(key = 1, table = [[0, 0], [2, 2]]));
