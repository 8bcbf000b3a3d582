text("x", $fn = 4);
$fa = 6;
text("y");
