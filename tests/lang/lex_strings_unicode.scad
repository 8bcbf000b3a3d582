// \u (4 hex digits) and \U (6 hex digits) escapes.
echo("\u263A");
echo("\u00e9", len("\u00e9"), ord("\u00e9"));
echo("\U01F600", len("\U01F600"), ord("\U01F600"));
echo("\u0041\u0042");
echo("\U000041");
echo("\u20AC", ord("\u20AC"));
echo("\u0000x");
echo("\uD800");
echo("\U10FFFF", ord("\U10FFFF"));
echo("\U110000");
echo("\u12", "\U1234");
