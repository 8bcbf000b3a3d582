// Baseline: process start-up and one echo, to read the other rows against.
echo("startup");
