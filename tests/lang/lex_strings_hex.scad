// \x hex escapes: two hex digits, 01 to 7f.
echo("\x41\x42\x43");
echo("\x61bc", "\x7e", "\x7F");
echo(len("\x41"), ord("\x41"));
echo("\x20|");
echo("\x09|", ord("\x09"));
echo("\x0a|");
echo("\x4a\x4B");
echo("\x4", "\x4g");
echo("\x80", "\xff");
echo("\x00x");
