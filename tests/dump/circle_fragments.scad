circle(1, $fn = 3);
circle(1, $fa = 7, $fs = 0.2);
$fn = 9;
circle();
