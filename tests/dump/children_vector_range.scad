module pick() { children([0, 2]); children([1 : 2]); }
pick() { cube(); sphere(); cylinder(); }
