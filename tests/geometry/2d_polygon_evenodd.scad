// overlapping polygon paths cancel (even-odd sanitation)
// compare: counts
linear_extrude(1) polygon([[0,0],[10,0],[10,10],[0,10],[5,5],[15,5],[15,15],[5,15]], [[0,1,2,3],[4,5,6,7]]);
