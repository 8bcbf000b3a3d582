// let needs parentheses.
echo(let x = 1 x);
