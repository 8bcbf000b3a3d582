// One closing parenthesis too many.
echo((1 + 2)));
