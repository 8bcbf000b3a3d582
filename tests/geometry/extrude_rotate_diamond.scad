// compare: counts
// a profile with two vertices on the axis
rotate_extrude($fn=5) polygon([[0,-2],[2,0],[0,2]]);
