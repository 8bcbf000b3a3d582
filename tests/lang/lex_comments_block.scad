/* Block comments. */
echo(1); /* after */
/* echo("not run"); */
echo(/* inside */ 2);
echo(3 /* before paren */);
/*
 multi
 line echo("no");
*/
echo(4);
/* /* not nested */
echo(5);
/** doc-style **/
echo(6);
echo(7 /***/ + /**/ 1);
x = /* in an assignment */ 8;
echo(x);
