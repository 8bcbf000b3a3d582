// The assert statement.
assert(true);
assert(1 == 1, "never printed");
echo("passed");
assert(false, "statement assert failed");
echo("not reached");
