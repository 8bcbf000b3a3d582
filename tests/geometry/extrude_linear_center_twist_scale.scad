// compare: counts
// centered, twisted and uniformly scaled, default fragments
linear_extrude(height=5, center=true, twist=60, scale=0.5) circle(3);
