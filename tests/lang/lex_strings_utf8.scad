// Literal UTF-8 text in strings: length and indexing count code points.
s = "héllo wörld";
echo(s, len(s));
echo(s[1], s[7]);
e = "€$¢";
echo(len(e), e[0], e[1], e[2], ord(e[0]));
echo("日本語", len("日本語"), "日本語"[2]);
echo("😀", len("😀"), ord("😀"));
echo([for (c = "aé€😀") c]);
echo([for (c = "aé€😀") ord(c)]);
