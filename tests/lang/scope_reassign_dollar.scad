// Reassigned $ variables.
$q = 1;
$q = 2;
echo($q);
$fn = 5;
$fn = 6;
echo($fn);
