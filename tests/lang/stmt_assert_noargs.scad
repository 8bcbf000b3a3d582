// assert() without arguments.
assert();
echo("after");
