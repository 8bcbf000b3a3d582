// offset(r) of a concave L
// compare: counts
linear_extrude(2) offset(r=0.4) polygon([[0,0],[6,0],[6,1],[1,1],[1,5],[0,5]]);
