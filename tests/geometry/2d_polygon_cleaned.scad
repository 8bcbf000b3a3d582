// near-duplicate and near-collinear vertices vanish in Clipper's cleaning
// compare: counts
linear_extrude(height=3, twist=45, center=true) polygon([[0,0],[5,0],[5,0.000001],[5,5],[2.5,5.00002],[0,5]]);
