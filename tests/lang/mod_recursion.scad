// Modules recurse.
module countdown(n) {
  echo(n);
  if (n > 0) countdown(n - 1);
}
countdown(5);
module tree(d) {
  if (d > 0) { tree(d - 1); tree(d - 1); } else echo("leaf");
}
tree(3);
