union() { square(); cube(); }
linear_extrude(1) union() { square(); circle(); }
