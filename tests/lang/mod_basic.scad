// Module definition and instantiation.
module hello() echo("hello");
module with_body() { echo("body 1"); echo("body 2"); }
module params(a, b) echo(a, b);
hello();
with_body();
params(1, 2);
params("x");
params();
module empty() {}
empty();
module semi();
semi();
