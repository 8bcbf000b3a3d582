// Endless module recursion is detected.
module tree(n) { if (n > 0) tree(n - 1); }
tree(100);
echo("tree ok");
module endless(n) { endless(n + 1); }
endless(0);
