// Control characters, code-point boundaries of UTF-8 and string comparisons.
echo("\x01\x02\x1f\x7f");
echo(chr(1), chr(31), chr(127), chr(128), chr(160));
echo(str(chr(0)), len(chr(0)), len(str("a", chr(0), "b")));
echo(["\x01"]);
echo(ord("\x7f"), ord(chr(128)), ord(chr(2047)), ord(chr(2048)), ord(chr(65535)), ord(chr(65536)));
echo(search("\u00e9", "caf\u00e9 \u00e9", 0));
echo("a" < "\u00e9", "\u00e9" < "\U01F600");
echo([for (c = "\U01F600\u00e9") c]);
echo(len(str([1,2,3])), str("x")[0]);
echo("abc"[-0.5], "abc"[2.999], "abc"[3]);
echo(str(1.0), str(-1.50), str(1e0), str(0x1));
s = "\\\\\""; echo(s, len(s));
