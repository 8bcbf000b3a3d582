// Builtin functions with too many, too few or named arguments.
echo(parent_module(1, 2));
echo(version(1, 2), version_num(3));
echo(is_undef(1, 2), is_list());
echo(len([1], [2]), str(a = 1, 2));
echo(concat(a = [1]));
echo(norm([1,2], 3), cross([1,0,0], [0,1,0], 1));
echo(chr(65, b = 1));
echo(search(1, [1], 0, 0, 0));
echo(lookup(1, [[0,0],[2,2]], 3));
echo(rands(0, 1, 2, 3, 4));
echo(round(1.5, 2), abs(x = -1));
echo(min(a = 1), max(b = [1, 2]));
echo(ord("a", 1), ord(s = "a"));
function f(a) = a; echo(f(a = 1, a = 2), f(1, 2, 3));
