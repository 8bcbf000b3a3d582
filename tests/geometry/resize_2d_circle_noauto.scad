// 2D resize with a zero in newsize and auto = false: y keeps its size
// compare: counts
linear_extrude(1) resize([5, 0], auto = false) circle(1, $fn = 20);
