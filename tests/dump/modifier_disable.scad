*cube();
sphere();
union() { *cube(); cylinder(); }
