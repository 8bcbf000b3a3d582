module m() { cube(); sphere(); }
#m();
%m();
