// A call with only a comma.
echo(,);
