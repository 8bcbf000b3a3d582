// polygon vertices go through Clipper's 2^16 grid before a twisted extrusion
// compare: counts
linear_extrude(height=5, twist=77) polygon([[0,0],[10.3,0.7],[3.33,7.1]]);
