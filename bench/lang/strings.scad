// String building: repeated str() concatenation, chr/ord round trips and search.
function build(n, s = "") = n == 0 ? s : build(n - 1, str(s, chr(97 + n % 26)));
s = build(4000);
echo(len(s), s[0], s[3999]);
codes = [for (c = s) ord(c)];
echo(len(codes), chr(codes[0]), codes[100]);
function join(v, sep, i = 0, acc = "") =
  i >= len(v) ? acc : join(v, sep, i + 1, i == 0 ? str(v[0]) : str(acc, sep, v[i]));
j = join([for (i = [0:1499]) i], ",");
echo(len(j));
echo(len(search("a", s, 0)));
