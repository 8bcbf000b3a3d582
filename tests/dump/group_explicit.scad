group() { cube(); sphere(); }
group();
group() group() cube();
