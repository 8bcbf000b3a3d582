linear_extrude(height = 1, $fn = 12) circle();
$fa = 2;
linear_extrude(height = 1, twist = 30) circle();
