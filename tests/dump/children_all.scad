module wrap() { children(); }
wrap() { cube(); sphere(); }
wrap() cube();
wrap();
