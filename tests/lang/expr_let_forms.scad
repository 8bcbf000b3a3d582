// let forms: forward references, sequential bindings, rebinding, closures over let, $ variables, blocks.
let (a = b, b = 2) echo(a, b);
echo(let (a = b, b = 2) [a, b]);
for (i = [0:1]) let (j = i * 2) echo(i, j);
let (a = 1) let (a = a + 1) echo(a);
echo([let (a = 1, b = [a, a]) each b]);
echo(let (a = 1) let (f = function() a) let (a = 2) f());
let ($fn = 5) cylinder(h = 1, r = 1); echo($fn);
module m8() let (x = 1) { echo(x); y = x + 1; echo(y); } m8();
for (i = [0:1]) { let (k = i) echo(k); }
echo(let (a = 1, b = a + 1, a = 10) [a, b]);
