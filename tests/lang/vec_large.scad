// Large values: 100,000-element vectors, long strings, search over them.
echo([for (i = [0:99999]) i][99999]);
v = [for (i = [0:999]) [i, str(i)]];
echo(len(v), v[999]);
echo(len(str([for (i = [0:9999]) i])));
s = [for (i = [0:300]) chr(65 + i % 26)];
echo(len(s), str(s[0], s[300]));
echo(search(3, [for (i = [0:9]) i % 4], 0));
