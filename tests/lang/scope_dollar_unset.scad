// Reading $ names that were never set.
echo($undefined_dollar);
module m() { echo($also_unset); }
m();
echo(is_undef($nothing));
