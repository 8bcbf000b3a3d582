// Endless mutual recursion.
function a(n) = b(n) + 1;
function b(n) = a(n) + 1;
echo(a(0));
