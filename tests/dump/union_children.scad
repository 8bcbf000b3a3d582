union() { cube(); sphere(); }
union() cube();
