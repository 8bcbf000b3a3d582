offset("a") square();
offset(r = undef) square();
offset(delta = [1]) square();
