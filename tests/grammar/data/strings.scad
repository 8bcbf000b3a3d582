// String escapes: each line prints the code points openscad decodes a string literal to.
// strings.expected.echo is openscad 2021.01's output (see ../README.md).
echo([for (c = "abc") ord(c)]);
echo([for (c = "\n\t\r\\\"") ord(c)]);
echo([for (c = "\x41\x7f\x01\x00z") ord(c)]);
echo([for (c = "\x80\x8f\xff") ord(c)]);
echo([for (c = "\x4") ord(c)]);
echo([for (c = "\u00e9\u20ac\u0041\u0000.") ord(c)]);
echo([for (c = "\U01F600\U000041\U10FFFF\U110000\U000000") ord(c)]);
echo([for (c = "\uD800\uDFFF\uFFFF") ord(c)]);
echo([for (c = "\u12\U1234") ord(c)]);
echo([for (c = "\q\a\b\0\'\ ") ord(c)]);
echo([for (c = "line
break") ord(c)]);
echo([for (c = "back\
slash") ord(c)]);
echo([for (c = "é€😀") ord(c)]);
echo([for (c = "//not a comment /* nor this */") ord(c)]);
echo([for (c = "") ord(c)]);
echo([for (c = "\\x41\\\\") ord(c)]);
