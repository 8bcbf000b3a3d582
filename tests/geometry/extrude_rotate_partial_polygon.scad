// a partial turn of a triangle: both end caps
// compare: counts
rotate_extrude(angle=45) polygon([[1,0],[4,0],[2,3]]);
