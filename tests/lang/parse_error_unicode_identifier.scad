// Non-ASCII letters are not identifier characters.
é = 1;
echo(é);
