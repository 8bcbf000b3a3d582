// A ternary without its else part.
x = true ? 1;
