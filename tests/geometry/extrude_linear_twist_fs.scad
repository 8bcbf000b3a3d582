// twist with a hexagon and a small $fs
// compare: counts
linear_extrude(height=4, twist=180, $fs=0.5) circle(3, $fn=6);
