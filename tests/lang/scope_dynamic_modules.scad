// Probe: scope dynamic modules.
$a = 1;
module m() { echo($a); $a = 2; n(); }
module n() { echo("n", $a); }
m();
m($a = 5);
function g() = $b;
module p() { $b = "p"; echo(g()); q() echo(g()); }
module q() { $b = "q"; children(); }
p();
module r($c = 3) echo($c);
r();
$c = 9;
r();
r($c = 1);
