cube() else sphere();
