square();
