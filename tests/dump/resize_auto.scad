resize([2, 0, 0], auto = true) cube();
resize([2, 0, 0], auto = [true, false, true]) cube();
resize([2, 0, 0], [false, true]) cube();
resize([2, 0, 0], auto = 1) cube();
