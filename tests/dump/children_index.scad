module pick() { children(1); children(0); }
pick() { cube(); sphere(); cylinder(); }
