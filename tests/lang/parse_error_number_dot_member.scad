// "5.x" lexes as the number "5." followed by the name x.
echo(5.x);
