// Built-in special variables and their defaults.
echo($fn, $fa, $fs);
echo($t);
echo($preview);
echo($vpr, $vpt, $vpd, $vpf);
echo($children);
echo($parent_modules);
module m() { echo($fn, $fa, $fs); }
m($fn = 12);
m($fa = 6, $fs = 0.5);
$fn = 30;
m();
