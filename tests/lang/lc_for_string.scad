// Iterating a string yields its characters.
echo([for (c = "abc") c]);
echo([for (c = "") c]);
echo([for (c = "héllo") c]);
echo([for (c = "abc") ord(c)]);
echo([for (c = "a b") c == " " ? "_" : c]);
echo(str([for (c = "reverse") c]));
s = "stressed";
echo([for (i = [len(s) - 1:-1:0]) s[i]]);
