// Keywords cannot be assigned.
let = 1;
echo(let);
