// The conditional operator: lowest precedence, right associative.
echo(true ? 1 : 2);
echo(false ? 1 : 2);
echo(true ? false ? 1 : 2 : 3);
echo(false ? 1 : true ? 2 : 3);
echo(false ? 1 : false ? 2 : 3);
echo(1 + 1 == 2 ? "yes" : "no");
echo(true ? 1 : 2 + 10);
echo((true ? 1 : 2) + 10);
echo(true || false ? "a" : "b");
echo(0 ? "t" : "f", 1 ? "t" : "f", "" ? "t" : "f", "x" ? "t" : "f");
echo([] ? "t" : "f", [0] ? "t" : "f", undef ? "t" : "f");
