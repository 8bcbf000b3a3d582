// Every binary operator on every pair of value types, with the warnings 2021.01 prints.
vals = [undef, true, 2, "s", [1, 2], [0:2], function(x) x];
ops = [
  ["+", function(a, b) a + b], ["-", function(a, b) a - b], ["*", function(a, b) a * b],
  ["/", function(a, b) a / b], ["%", function(a, b) a % b], ["^", function(a, b) a ^ b]
];
for (op = ops, a = vals, b = vals) echo(op[0], a, b, op[1](a, b));
