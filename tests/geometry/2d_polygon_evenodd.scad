// even-odd sanitation: a second path inside the first, same orientation, becomes a hole
// (a non-zero fill would keep it solid)
// compare: counts
linear_extrude(1) polygon([[0,0],[10,0],[10,10],[0,10],[3,3],[7,3],[7,7],[3,7]], [[0,1,2,3],[4,5,6,7]]);
