// Assigning to a constant keyword.
true = 0;
