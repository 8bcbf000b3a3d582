// 2D resize of a polygon with an auto vector: x follows y's scale, y is given
linear_extrude(2) resize([0, 3], auto = [true, false]) polygon([[0, 0], [4, 0], [3, 2], [1, 3]]);
