module shape_pair() { cube(); sphere(); }
