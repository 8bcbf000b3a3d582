// a concave profile touching the axis, odd $fn
// compare: counts
rotate_extrude($fn=7) polygon([[0,0],[2,0],[2,2],[1,1],[0,2]]);
