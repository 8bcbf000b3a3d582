// Children are evaluated in the caller's scope but see the module's $ variables.
x = "caller";
module m() { x = "module"; $y = "dynamic from module"; children(); }
m() echo(x, $y);
module loop() for ($i = [0:2]) children();
loop() echo("i", $i);
