module m() { child(0); child(1); child(); }
m() { cube(); sphere(); }
