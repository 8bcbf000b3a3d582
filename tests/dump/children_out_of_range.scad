module pick() { children(5); children(-1); children("a"); children([0, 9]); }
pick() { cube(); sphere(); }
