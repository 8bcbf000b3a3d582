// Nested blocks and modules instantiated from blocks.
module m(x) { { { echo("deep", x); } } }
{ m(1); { m(2); } }
for (i = [0:1]) { { m(i); } }
