// compare: counts
// a twisted thin ring from an inward offset
linear_extrude(height=2, twist=10) offset(delta=-0.2) difference() { circle(5, $fn=40); circle(4, $fn=40); }
