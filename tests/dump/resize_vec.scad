resize([2, 3, 4]) cube();
resize(newsize = [1, 0, 0]) sphere();
resize([5, 5]) square();
