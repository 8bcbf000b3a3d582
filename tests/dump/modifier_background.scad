%cube();
difference() { cube(); %sphere(); }
