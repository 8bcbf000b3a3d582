// $ names are dynamically scoped: callers' values are seen by callees.
$x = "top";
module show() { echo("show", $x); }
module set_and_show() { $x = "module"; show(); }
show();
set_and_show();
show($x = "argument");
function fx() = $x;
echo(fx());
module call_fx() { $x = "from module"; echo(fx()); }
call_fx();
echo(let ($x = "let") fx());
