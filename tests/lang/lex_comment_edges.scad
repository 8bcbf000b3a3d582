// Comment markers inside strings and strings inside comments.
echo("/* not a comment */", "// not either");
/* "a string in a comment */ echo("after block comment");
// "unterminated string in a line comment
echo("after line comment");
echo(1 /* a */ /* b */ + /* c */ 2);
/**/echo("empty block comment");
/* * / not the end */ echo("star slash split");
echo("*/");
x = 1; /* trailing */ y = 2; // two statements around a comment
echo(x, y);
