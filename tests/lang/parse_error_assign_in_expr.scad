// Assignment is not an expression.
echo((a = 3));
