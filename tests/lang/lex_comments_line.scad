// Line comments.
echo(1); // after a statement
// echo("not run");
echo(2 // inside an argument list
);
echo(3); //// many slashes
x = 4; // x
echo(x);//no space
//
echo(5);
// last line without newline
// a comment on the last line without a final newline
echo("ok");
// end