// Numeric edge cases across builtins: signed zeros, tiny and huge arguments, log bases.
echo(is_num(1/0), is_num(0/0), is_list([0:1]), is_string(chr(65)));
echo(1 == 1.0000000000000002, 0.1 * 3 == 0.3);
echo([0:1] == [0:1:1]);
echo(len("\u00e9\u0301"));
echo(ord("\u0301"));
echo(str(1,2,3) == "123");
echo(chr(955), chr([955, 956]));
echo(concat("a", ["b"], [["c"]]));
echo(round(0.5), round(1.5), round(-0.5), round(2.5000001));
echo(floor(-1e-300), ceil(1e-300));
echo(atan2(-0, -1), atan2(0, -1), atan2(-1e-300, -1));
echo(sin(180 * 1e15), cos(1e22));
echo(exp(log(2, 8)));
echo(log(0, 5), log(1, 5), log(-2, 4), log(2, -4));
echo(pow(-1, 0.5), pow(0, -0.5), pow(-0, -1));
