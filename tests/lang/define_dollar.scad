// args: -D $fn=24 -D $special="dyn"
module m() echo($fn, $special);
m();
echo($fn);
