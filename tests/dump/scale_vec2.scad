scale([2, 3]) square();
