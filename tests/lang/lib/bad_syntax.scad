// Helper: not a corpus entry. A syntax error on line 3.
echo("bad_syntax start");
x = = 2;
