mirror([1, 1]) square();
