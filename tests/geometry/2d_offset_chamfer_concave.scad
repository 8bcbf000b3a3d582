// offset(delta, chamfer) of a concave L
// compare: counts
linear_extrude(1) offset(delta=0.7, chamfer=true) polygon([[0,0],[6,0],[6,1],[1,1],[1,5],[0,5]]);
