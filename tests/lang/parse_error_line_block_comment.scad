/* The error line counts
   the newlines
   inside a block comment. */
echo(1);
/*
*/ x = 1 +;
