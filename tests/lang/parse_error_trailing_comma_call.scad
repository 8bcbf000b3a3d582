// A trailing comma in a call.
echo(1, 2,);
