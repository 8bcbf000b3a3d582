sphere();
