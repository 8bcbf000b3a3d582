// An overflowing literal in an expression.
echo(-1e309);
